# generated: exoter courses generate --seed 23 (course 178)
name: gen-s23-0178
start_x_m: -0.5
segments:
- {length_m: 1.186, terrain: 5, slope_deg: 0.0}
- {length_m: 0.641, terrain: 5, slope_deg: 2.0}
- {length_m: 0.556, terrain: 4, slope_deg: 1.5}
- {length_m: 0.728, terrain: 3, slope_deg: 0.0}
