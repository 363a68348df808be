# generated: exoter courses generate --seed 23 (course 195)
name: gen-s23-0195
start_x_m: -0.5
segments:
- {length_m: 1.069, terrain: 6, slope_deg: 2.5}
- {length_m: 0.903, terrain: 2, slope_deg: 0.0}
