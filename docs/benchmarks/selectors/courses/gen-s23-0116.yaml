# generated: exoter courses generate --seed 23 (course 116)
name: gen-s23-0116
start_x_m: -0.5
segments:
- {length_m: 1.121, terrain: 4, slope_deg: 0.0}
- {length_m: 0.908, terrain: 5, slope_deg: 0.0}
- {length_m: 0.59, terrain: 1, slope_deg: 8.0}
- {length_m: 0.793, terrain: 6, slope_deg: 2.0}
