# generated: exoter courses generate --seed 23 (course 159)
name: gen-s23-0159
start_x_m: -0.5
segments:
- {length_m: 1.162, terrain: 5, slope_deg: 4.0}
- {length_m: 0.962, terrain: 2, slope_deg: 0.0}
- {length_m: 0.89, terrain: 2, slope_deg: 2.0}
- {length_m: 0.915, terrain: 5, slope_deg: 0.5}
