# generated: exoter courses generate --seed 23 (course 10)
name: gen-s23-0010
start_x_m: -0.5
segments:
- {length_m: 1.283, terrain: 1, slope_deg: 0.0}
- {length_m: 0.932, terrain: 3, slope_deg: 0.0}
- {length_m: 0.885, terrain: 5, slope_deg: 2.0}
- {length_m: 0.962, terrain: 2, slope_deg: 0.0}
