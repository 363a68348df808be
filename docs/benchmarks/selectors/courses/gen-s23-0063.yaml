# generated: exoter courses generate --seed 23 (course 63)
name: gen-s23-0063
start_x_m: -0.5
segments:
- {length_m: 1.049, terrain: 3, slope_deg: 0.0}
- {length_m: 0.968, terrain: 1, slope_deg: 0.0}
- {length_m: 0.741, terrain: 1, slope_deg: 5.5}
