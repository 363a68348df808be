# generated: exoter courses generate --seed 23 (course 170)
name: gen-s23-0170
start_x_m: -0.5
segments:
- {length_m: 1.099, terrain: 6, slope_deg: 0.5}
- {length_m: 0.642, terrain: 1, slope_deg: 9.5}
- {length_m: 0.927, terrain: 2, slope_deg: 7.5}
- {length_m: 0.992, terrain: 3, slope_deg: 0.0}
