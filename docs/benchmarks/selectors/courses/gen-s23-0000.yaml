# generated: exoter courses generate --seed 23 (course 0)
name: gen-s23-0000
start_x_m: -0.5
segments:
- {length_m: 1.175, terrain: 5, slope_deg: 0.0}
- {length_m: 0.557, terrain: 1, slope_deg: 2.5}
