# generated: exoter courses generate --seed 23 (course 120)
name: gen-s23-0120
start_x_m: -0.5
segments:
- {length_m: 0.998, terrain: 5, slope_deg: 0.0}
- {length_m: 0.58, terrain: 6, slope_deg: 1.5}
