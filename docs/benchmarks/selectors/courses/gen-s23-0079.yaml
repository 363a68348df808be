# generated: exoter courses generate --seed 23 (course 79)
name: gen-s23-0079
start_x_m: -0.5
segments:
- {length_m: 1.142, terrain: 6, slope_deg: 1.5}
- {length_m: 0.838, terrain: 3, slope_deg: 0.0}
- {length_m: 0.731, terrain: 4, slope_deg: 0.0}
- {length_m: 0.507, terrain: 6, slope_deg: 1.0}
