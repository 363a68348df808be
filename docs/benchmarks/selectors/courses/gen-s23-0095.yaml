# generated: exoter courses generate --seed 23 (course 95)
name: gen-s23-0095
start_x_m: -0.5
segments:
- {length_m: 0.99, terrain: 5, slope_deg: 0.0}
- {length_m: 0.819, terrain: 5, slope_deg: 3.0}
- {length_m: 0.822, terrain: 5, slope_deg: 5.0}
- {length_m: 0.874, terrain: 6, slope_deg: 2.0}
