# generated: exoter courses generate --seed 23 (course 112)
name: gen-s23-0112
start_x_m: -0.5
segments:
- {length_m: 1.028, terrain: 4, slope_deg: 3.0}
- {length_m: 0.648, terrain: 2, slope_deg: 0.0}
- {length_m: 0.793, terrain: 6, slope_deg: 0.0}
- {length_m: 0.673, terrain: 3, slope_deg: 3.5}
