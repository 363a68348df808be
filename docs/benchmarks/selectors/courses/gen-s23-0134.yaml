# generated: exoter courses generate --seed 23 (course 134)
name: gen-s23-0134
start_x_m: -0.5
segments:
- {length_m: 1.136, terrain: 5, slope_deg: 3.0}
- {length_m: 0.6, terrain: 2, slope_deg: 0.0}
- {length_m: 0.85, terrain: 3, slope_deg: 0.0}
