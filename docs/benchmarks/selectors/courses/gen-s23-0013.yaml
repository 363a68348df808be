# generated: exoter courses generate --seed 23 (course 13)
name: gen-s23-0013
start_x_m: -0.5
segments:
- {length_m: 1.256, terrain: 1, slope_deg: 12.0}
- {length_m: 0.593, terrain: 2, slope_deg: 0.0}
- {length_m: 0.749, terrain: 3, slope_deg: 11.5}
