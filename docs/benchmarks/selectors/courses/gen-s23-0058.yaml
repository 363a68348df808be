# generated: exoter courses generate --seed 23 (course 58)
name: gen-s23-0058
start_x_m: -0.5
segments:
- {length_m: 1.013, terrain: 6, slope_deg: 0.5}
- {length_m: 0.99, terrain: 5, slope_deg: 0.0}
