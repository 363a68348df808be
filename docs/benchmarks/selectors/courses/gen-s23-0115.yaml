# generated: exoter courses generate --seed 23 (course 115)
name: gen-s23-0115
start_x_m: -0.5
segments:
- {length_m: 1.129, terrain: 3, slope_deg: 7.0}
- {length_m: 0.718, terrain: 3, slope_deg: 4.5}
- {length_m: 0.531, terrain: 6, slope_deg: 0.0}
- {length_m: 0.756, terrain: 4, slope_deg: 5.5}
