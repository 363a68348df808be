# generated: exoter courses generate --seed 23 (course 26)
name: gen-s23-0026
start_x_m: -0.5
segments:
- {length_m: 1.197, terrain: 1, slope_deg: 0.0}
- {length_m: 0.972, terrain: 3, slope_deg: 0.0}
- {length_m: 0.636, terrain: 1, slope_deg: 0.0}
