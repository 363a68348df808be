# generated: exoter courses generate --seed 23 (course 3)
name: gen-s23-0003
start_x_m: -0.5
segments:
- {length_m: 1.087, terrain: 5, slope_deg: 0.0}
- {length_m: 0.728, terrain: 3, slope_deg: 0.0}
