# generated: exoter courses generate --seed 23 (course 190)
name: gen-s23-0190
start_x_m: -0.5
segments:
- {length_m: 0.954, terrain: 3, slope_deg: 0.0}
- {length_m: 0.856, terrain: 1, slope_deg: 0.0}
