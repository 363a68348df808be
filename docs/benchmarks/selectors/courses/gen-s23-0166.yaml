# generated: exoter courses generate --seed 23 (course 166)
name: gen-s23-0166
start_x_m: -0.5
segments:
- {length_m: 1.055, terrain: 4, slope_deg: 0.0}
- {length_m: 0.518, terrain: 6, slope_deg: 0.0}
