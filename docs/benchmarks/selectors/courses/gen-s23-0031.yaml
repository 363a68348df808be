# generated: exoter courses generate --seed 23 (course 31)
name: gen-s23-0031
start_x_m: -0.5
segments:
- {length_m: 1.287, terrain: 2, slope_deg: 4.0}
- {length_m: 0.555, terrain: 2, slope_deg: 10.0}
- {length_m: 0.951, terrain: 6, slope_deg: 0.0}
- {length_m: 0.795, terrain: 2, slope_deg: 0.0}
