# generated: exoter courses generate --seed 23 (course 124)
name: gen-s23-0124
start_x_m: -0.5
segments:
- {length_m: 1.084, terrain: 5, slope_deg: 0.0}
- {length_m: 0.767, terrain: 2, slope_deg: 0.0}
- {length_m: 0.942, terrain: 6, slope_deg: 2.5}
