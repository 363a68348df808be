# generated: exoter courses generate --seed 23 (course 119)
name: gen-s23-0119
start_x_m: -0.5
segments:
- {length_m: 1.215, terrain: 5, slope_deg: 0.0}
- {length_m: 0.934, terrain: 1, slope_deg: 0.0}
