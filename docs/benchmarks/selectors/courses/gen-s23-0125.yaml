# generated: exoter courses generate --seed 23 (course 125)
name: gen-s23-0125
start_x_m: -0.5
segments:
- {length_m: 0.997, terrain: 5, slope_deg: 1.0}
- {length_m: 0.566, terrain: 2, slope_deg: 0.0}
- {length_m: 0.758, terrain: 1, slope_deg: 8.0}
