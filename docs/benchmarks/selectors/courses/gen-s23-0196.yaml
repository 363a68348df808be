# generated: exoter courses generate --seed 23 (course 196)
name: gen-s23-0196
start_x_m: -0.5
segments:
- {length_m: 1.28, terrain: 5, slope_deg: 1.0}
- {length_m: 0.599, terrain: 5, slope_deg: 2.0}
- {length_m: 0.956, terrain: 3, slope_deg: 11.0}
