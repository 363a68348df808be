# generated: exoter courses generate --seed 23 (course 179)
name: gen-s23-0179
start_x_m: -0.5
segments:
- {length_m: 0.96, terrain: 2, slope_deg: 3.0}
- {length_m: 0.563, terrain: 5, slope_deg: 0.0}
- {length_m: 0.83, terrain: 1, slope_deg: 0.0}
- {length_m: 0.812, terrain: 5, slope_deg: 4.5}
