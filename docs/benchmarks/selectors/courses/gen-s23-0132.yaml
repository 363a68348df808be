# generated: exoter courses generate --seed 23 (course 132)
name: gen-s23-0132
start_x_m: -0.5
segments:
- {length_m: 1.092, terrain: 6, slope_deg: 1.0}
- {length_m: 0.791, terrain: 1, slope_deg: 0.0}
- {length_m: 0.631, terrain: 6, slope_deg: 0.0}
- {length_m: 0.592, terrain: 4, slope_deg: 0.0}
