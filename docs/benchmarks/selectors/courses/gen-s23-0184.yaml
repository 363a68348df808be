# generated: exoter courses generate --seed 23 (course 184)
name: gen-s23-0184
start_x_m: -0.5
segments:
- {length_m: 1.149, terrain: 1, slope_deg: 0.0}
- {length_m: 0.547, terrain: 5, slope_deg: 0.5}
- {length_m: 0.815, terrain: 1, slope_deg: 11.0}
- {length_m: 0.584, terrain: 5, slope_deg: 5.0}
