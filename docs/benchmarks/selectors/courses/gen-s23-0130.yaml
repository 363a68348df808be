# generated: exoter courses generate --seed 23 (course 130)
name: gen-s23-0130
start_x_m: -0.5
segments:
- {length_m: 1.257, terrain: 4, slope_deg: 4.0}
- {length_m: 0.876, terrain: 5, slope_deg: 1.5}
- {length_m: 0.899, terrain: 2, slope_deg: 0.0}
- {length_m: 0.632, terrain: 4, slope_deg: 0.0}
