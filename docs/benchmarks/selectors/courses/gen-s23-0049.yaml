# generated: exoter courses generate --seed 23 (course 49)
name: gen-s23-0049
start_x_m: -0.5
segments:
- {length_m: 1.091, terrain: 3, slope_deg: 7.0}
- {length_m: 0.831, terrain: 4, slope_deg: 2.5}
- {length_m: 0.886, terrain: 5, slope_deg: 2.5}
