# generated: exoter courses generate --seed 23 (course 22)
name: gen-s23-0022
start_x_m: -0.5
segments:
- {length_m: 1.057, terrain: 4, slope_deg: 8.0}
- {length_m: 0.997, terrain: 3, slope_deg: 8.0}
- {length_m: 0.645, terrain: 6, slope_deg: 0.0}
- {length_m: 0.563, terrain: 3, slope_deg: 9.0}
