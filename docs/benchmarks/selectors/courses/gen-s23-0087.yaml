# generated: exoter courses generate --seed 23 (course 87)
name: gen-s23-0087
start_x_m: -0.5
segments:
- {length_m: 1.164, terrain: 2, slope_deg: 7.5}
- {length_m: 0.935, terrain: 4, slope_deg: 0.0}
- {length_m: 0.631, terrain: 5, slope_deg: 0.0}
- {length_m: 0.85, terrain: 4, slope_deg: 0.0}
