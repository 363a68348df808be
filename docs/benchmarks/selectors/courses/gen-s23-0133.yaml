# generated: exoter courses generate --seed 23 (course 133)
name: gen-s23-0133
start_x_m: -0.5
segments:
- {length_m: 0.968, terrain: 6, slope_deg: 2.0}
- {length_m: 0.696, terrain: 6, slope_deg: 0.0}
