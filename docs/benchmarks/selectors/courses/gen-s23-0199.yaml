# generated: exoter courses generate --seed 23 (course 199)
name: gen-s23-0199
start_x_m: -0.5
segments:
- {length_m: 1.124, terrain: 3, slope_deg: 0.0}
- {length_m: 0.683, terrain: 1, slope_deg: 0.0}
- {length_m: 0.942, terrain: 6, slope_deg: 0.0}
