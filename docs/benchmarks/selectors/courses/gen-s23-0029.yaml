# generated: exoter courses generate --seed 23 (course 29)
name: gen-s23-0029
start_x_m: -0.5
segments:
- {length_m: 1.161, terrain: 3, slope_deg: 0.0}
- {length_m: 0.551, terrain: 2, slope_deg: 0.0}
- {length_m: 0.888, terrain: 2, slope_deg: 2.5}
