# generated: exoter courses generate --seed 23 (course 158)
name: gen-s23-0158
start_x_m: -0.5
segments:
- {length_m: 1.023, terrain: 3, slope_deg: 8.5}
- {length_m: 0.923, terrain: 2, slope_deg: 0.0}
- {length_m: 0.771, terrain: 3, slope_deg: 3.0}
- {length_m: 0.539, terrain: 6, slope_deg: 0.0}
