# generated: exoter courses generate --seed 23 (course 102)
name: gen-s23-0102
start_x_m: -0.5
segments:
- {length_m: 1.083, terrain: 4, slope_deg: 0.0}
- {length_m: 0.508, terrain: 2, slope_deg: 5.5}
