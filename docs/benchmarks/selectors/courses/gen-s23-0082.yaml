# generated: exoter courses generate --seed 23 (course 82)
name: gen-s23-0082
start_x_m: -0.5
segments:
- {length_m: 1.067, terrain: 3, slope_deg: 0.0}
- {length_m: 0.876, terrain: 5, slope_deg: 0.0}
