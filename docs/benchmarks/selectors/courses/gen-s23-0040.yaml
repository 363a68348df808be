# generated: exoter courses generate --seed 23 (course 40)
name: gen-s23-0040
start_x_m: -0.5
segments:
- {length_m: 1.055, terrain: 4, slope_deg: 0.0}
- {length_m: 0.633, terrain: 1, slope_deg: 8.0}
- {length_m: 0.811, terrain: 4, slope_deg: 3.0}
- {length_m: 0.95, terrain: 1, slope_deg: 0.0}
