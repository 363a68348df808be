# generated: exoter courses generate --seed 23 (course 108)
name: gen-s23-0108
start_x_m: -0.5
segments:
- {length_m: 0.97, terrain: 5, slope_deg: 4.5}
- {length_m: 0.609, terrain: 5, slope_deg: 0.0}
