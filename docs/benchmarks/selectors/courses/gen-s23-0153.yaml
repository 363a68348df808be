# generated: exoter courses generate --seed 23 (course 153)
name: gen-s23-0153
start_x_m: -0.5
segments:
- {length_m: 1.193, terrain: 1, slope_deg: 0.0}
- {length_m: 0.847, terrain: 2, slope_deg: 8.5}
- {length_m: 0.923, terrain: 6, slope_deg: 0.0}
