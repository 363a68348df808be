# generated: exoter courses generate --seed 23 (course 81)
name: gen-s23-0081
start_x_m: -0.5
segments:
- {length_m: 1.033, terrain: 6, slope_deg: 1.0}
- {length_m: 0.983, terrain: 6, slope_deg: 0.0}
- {length_m: 0.915, terrain: 5, slope_deg: 0.0}
- {length_m: 0.839, terrain: 5, slope_deg: 3.0}
