# generated: exoter courses generate --seed 23 (course 123)
name: gen-s23-0123
start_x_m: -0.5
segments:
- {length_m: 0.964, terrain: 2, slope_deg: 9.5}
- {length_m: 0.831, terrain: 1, slope_deg: 3.0}
- {length_m: 0.775, terrain: 2, slope_deg: 0.0}
- {length_m: 0.589, terrain: 4, slope_deg: 0.0}
