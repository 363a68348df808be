# generated: exoter courses generate --seed 23 (course 100)
name: gen-s23-0100
start_x_m: -0.5
segments:
- {length_m: 1.084, terrain: 3, slope_deg: 0.5}
- {length_m: 0.829, terrain: 1, slope_deg: 0.0}
- {length_m: 0.924, terrain: 6, slope_deg: 0.0}
