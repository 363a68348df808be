# generated: exoter courses generate --seed 23 (course 191)
name: gen-s23-0191
start_x_m: -0.5
segments:
- {length_m: 1.191, terrain: 1, slope_deg: 3.5}
- {length_m: 0.572, terrain: 5, slope_deg: 1.5}
- {length_m: 0.589, terrain: 5, slope_deg: 5.0}
