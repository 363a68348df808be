# generated: exoter courses generate --seed 23 (course 154)
name: gen-s23-0154
start_x_m: -0.5
segments:
- {length_m: 1.252, terrain: 3, slope_deg: 8.0}
- {length_m: 0.919, terrain: 2, slope_deg: 3.0}
- {length_m: 0.769, terrain: 1, slope_deg: 8.0}
- {length_m: 0.99, terrain: 1, slope_deg: 6.0}
