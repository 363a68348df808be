# generated: exoter courses generate --seed 23 (course 149)
name: gen-s23-0149
start_x_m: -0.5
segments:
- {length_m: 0.989, terrain: 4, slope_deg: 4.0}
- {length_m: 0.933, terrain: 5, slope_deg: 0.0}
