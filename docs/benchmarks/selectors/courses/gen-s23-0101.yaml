# generated: exoter courses generate --seed 23 (course 101)
name: gen-s23-0101
start_x_m: -0.5
segments:
- {length_m: 1.3, terrain: 2, slope_deg: 11.5}
- {length_m: 0.827, terrain: 1, slope_deg: 0.0}
