# generated: exoter courses generate --seed 23 (course 107)
name: gen-s23-0107
start_x_m: -0.5
segments:
- {length_m: 1.272, terrain: 5, slope_deg: 2.0}
- {length_m: 0.548, terrain: 5, slope_deg: 0.0}
- {length_m: 0.852, terrain: 3, slope_deg: 0.0}
- {length_m: 0.87, terrain: 5, slope_deg: 0.0}
