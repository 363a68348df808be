# generated: exoter courses generate --seed 23 (course 93)
name: gen-s23-0093
start_x_m: -0.5
segments:
- {length_m: 1.244, terrain: 1, slope_deg: 0.0}
- {length_m: 0.635, terrain: 5, slope_deg: 0.0}
