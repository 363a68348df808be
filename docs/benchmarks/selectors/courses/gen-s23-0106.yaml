# generated: exoter courses generate --seed 23 (course 106)
name: gen-s23-0106
start_x_m: -0.5
segments:
- {length_m: 1.119, terrain: 5, slope_deg: 4.0}
- {length_m: 0.988, terrain: 1, slope_deg: 4.5}
- {length_m: 0.639, terrain: 1, slope_deg: 0.0}
- {length_m: 0.749, terrain: 2, slope_deg: 0.0}
