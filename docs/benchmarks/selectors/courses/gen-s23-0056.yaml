# generated: exoter courses generate --seed 23 (course 56)
name: gen-s23-0056
start_x_m: -0.5
segments:
- {length_m: 1.049, terrain: 3, slope_deg: 9.5}
- {length_m: 0.727, terrain: 4, slope_deg: 0.0}
- {length_m: 0.63, terrain: 6, slope_deg: 2.0}
