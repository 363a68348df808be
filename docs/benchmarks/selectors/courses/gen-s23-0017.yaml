# generated: exoter courses generate --seed 23 (course 17)
name: gen-s23-0017
start_x_m: -0.5
segments:
- {length_m: 1.041, terrain: 2, slope_deg: 5.5}
- {length_m: 0.744, terrain: 6, slope_deg: 1.0}
- {length_m: 0.994, terrain: 4, slope_deg: 1.0}
- {length_m: 0.881, terrain: 6, slope_deg: 0.0}
