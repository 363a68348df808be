# generated: exoter courses generate --seed 23 (course 59)
name: gen-s23-0059
start_x_m: -0.5
segments:
- {length_m: 1.027, terrain: 1, slope_deg: 0.0}
- {length_m: 0.962, terrain: 5, slope_deg: 0.0}
- {length_m: 0.815, terrain: 6, slope_deg: 2.5}
- {length_m: 0.604, terrain: 2, slope_deg: 0.0}
