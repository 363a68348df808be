# generated: exoter courses generate --seed 23 (course 94)
name: gen-s23-0094
start_x_m: -0.5
segments:
- {length_m: 1.08, terrain: 6, slope_deg: 2.5}
- {length_m: 0.736, terrain: 5, slope_deg: 5.0}
- {length_m: 0.875, terrain: 6, slope_deg: 2.5}
