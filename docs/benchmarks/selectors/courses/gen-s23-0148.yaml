# generated: exoter courses generate --seed 23 (course 148)
name: gen-s23-0148
start_x_m: -0.5
segments:
- {length_m: 1.156, terrain: 5, slope_deg: 3.0}
- {length_m: 0.626, terrain: 4, slope_deg: 3.0}
- {length_m: 0.613, terrain: 4, slope_deg: 8.5}
