# generated: exoter courses generate --seed 23 (course 72)
name: gen-s23-0072
start_x_m: -0.5
segments:
- {length_m: 1.223, terrain: 5, slope_deg: 0.0}
- {length_m: 0.886, terrain: 6, slope_deg: 1.0}
- {length_m: 0.961, terrain: 5, slope_deg: 1.5}
- {length_m: 0.664, terrain: 1, slope_deg: 0.5}
