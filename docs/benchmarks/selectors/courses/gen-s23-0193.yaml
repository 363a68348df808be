# generated: exoter courses generate --seed 23 (course 193)
name: gen-s23-0193
start_x_m: -0.5
segments:
- {length_m: 1.259, terrain: 3, slope_deg: 0.0}
- {length_m: 0.718, terrain: 2, slope_deg: 8.5}
- {length_m: 0.523, terrain: 6, slope_deg: 3.0}
