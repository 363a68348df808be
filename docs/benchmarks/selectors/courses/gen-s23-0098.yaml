# generated: exoter courses generate --seed 23 (course 98)
name: gen-s23-0098
start_x_m: -0.5
segments:
- {length_m: 1.166, terrain: 3, slope_deg: 0.0}
- {length_m: 0.599, terrain: 2, slope_deg: 0.0}
- {length_m: 0.644, terrain: 6, slope_deg: 0.0}
- {length_m: 0.883, terrain: 2, slope_deg: 1.0}
