# generated: exoter courses generate --seed 23 (course 165)
name: gen-s23-0165
start_x_m: -0.5
segments:
- {length_m: 0.969, terrain: 2, slope_deg: 6.0}
- {length_m: 0.51, terrain: 3, slope_deg: 1.5}
- {length_m: 0.756, terrain: 6, slope_deg: 0.5}
