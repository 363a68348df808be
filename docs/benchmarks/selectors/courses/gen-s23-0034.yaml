# generated: exoter courses generate --seed 23 (course 34)
name: gen-s23-0034
start_x_m: -0.5
segments:
- {length_m: 1.211, terrain: 4, slope_deg: 6.5}
- {length_m: 0.644, terrain: 6, slope_deg: 2.5}
- {length_m: 0.858, terrain: 1, slope_deg: 5.0}
