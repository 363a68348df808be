# generated: exoter courses generate --seed 23 (course 121)
name: gen-s23-0121
start_x_m: -0.5
segments:
- {length_m: 1.103, terrain: 3, slope_deg: 0.0}
- {length_m: 0.63, terrain: 4, slope_deg: 1.0}
- {length_m: 0.799, terrain: 2, slope_deg: 8.0}
- {length_m: 0.891, terrain: 4, slope_deg: 2.0}
