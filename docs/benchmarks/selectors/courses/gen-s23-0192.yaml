# generated: exoter courses generate --seed 23 (course 192)
name: gen-s23-0192
start_x_m: -0.5
segments:
- {length_m: 1.208, terrain: 5, slope_deg: 4.5}
- {length_m: 0.782, terrain: 6, slope_deg: 0.5}
- {length_m: 0.957, terrain: 2, slope_deg: 9.0}
