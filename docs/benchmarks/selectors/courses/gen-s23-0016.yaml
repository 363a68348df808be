# generated: exoter courses generate --seed 23 (course 16)
name: gen-s23-0016
start_x_m: -0.5
segments:
- {length_m: 1.257, terrain: 4, slope_deg: 7.0}
- {length_m: 0.962, terrain: 6, slope_deg: 0.0}
- {length_m: 0.831, terrain: 5, slope_deg: 3.0}
- {length_m: 0.652, terrain: 3, slope_deg: 9.0}
