# generated: exoter courses generate --seed 23 (course 75)
name: gen-s23-0075
start_x_m: -0.5
segments:
- {length_m: 1.137, terrain: 2, slope_deg: 6.0}
- {length_m: 0.862, terrain: 2, slope_deg: 0.0}
