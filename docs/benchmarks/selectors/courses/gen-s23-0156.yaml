# generated: exoter courses generate --seed 23 (course 156)
name: gen-s23-0156
start_x_m: -0.5
segments:
- {length_m: 1.054, terrain: 5, slope_deg: 0.0}
- {length_m: 0.859, terrain: 5, slope_deg: 5.0}
- {length_m: 0.554, terrain: 1, slope_deg: 11.0}
- {length_m: 0.596, terrain: 5, slope_deg: 5.5}
