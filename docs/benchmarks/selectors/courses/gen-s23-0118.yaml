# generated: exoter courses generate --seed 23 (course 118)
name: gen-s23-0118
start_x_m: -0.5
segments:
- {length_m: 1.297, terrain: 4, slope_deg: 5.5}
- {length_m: 0.533, terrain: 3, slope_deg: 0.0}
