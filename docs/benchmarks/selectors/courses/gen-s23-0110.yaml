# generated: exoter courses generate --seed 23 (course 110)
name: gen-s23-0110
start_x_m: -0.5
segments:
- {length_m: 1.093, terrain: 6, slope_deg: 0.0}
- {length_m: 0.55, terrain: 1, slope_deg: 4.5}
- {length_m: 0.755, terrain: 5, slope_deg: 0.0}
- {length_m: 0.675, terrain: 2, slope_deg: 0.0}
