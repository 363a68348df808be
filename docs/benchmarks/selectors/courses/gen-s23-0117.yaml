# generated: exoter courses generate --seed 23 (course 117)
name: gen-s23-0117
start_x_m: -0.5
segments:
- {length_m: 1.043, terrain: 6, slope_deg: 3.0}
- {length_m: 0.734, terrain: 3, slope_deg: 0.0}
- {length_m: 0.718, terrain: 2, slope_deg: 0.0}
- {length_m: 0.859, terrain: 3, slope_deg: 0.0}
