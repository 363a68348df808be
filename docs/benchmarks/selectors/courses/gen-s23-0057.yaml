# generated: exoter courses generate --seed 23 (course 57)
name: gen-s23-0057
start_x_m: -0.5
segments:
- {length_m: 1.139, terrain: 6, slope_deg: 0.0}
- {length_m: 0.668, terrain: 4, slope_deg: 9.0}
- {length_m: 0.587, terrain: 3, slope_deg: 0.0}
