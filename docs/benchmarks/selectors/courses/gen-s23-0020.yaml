# generated: exoter courses generate --seed 23 (course 20)
name: gen-s23-0020
start_x_m: -0.5
segments:
- {length_m: 1.125, terrain: 5, slope_deg: 4.5}
- {length_m: 0.531, terrain: 3, slope_deg: 5.0}
- {length_m: 0.738, terrain: 1, slope_deg: 0.0}
- {length_m: 0.821, terrain: 4, slope_deg: 9.0}
