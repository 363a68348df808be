# generated: exoter courses generate --seed 23 (course 84)
name: gen-s23-0084
start_x_m: -0.5
segments:
- {length_m: 1.287, terrain: 2, slope_deg: 10.5}
- {length_m: 0.85, terrain: 3, slope_deg: 7.5}
- {length_m: 0.628, terrain: 6, slope_deg: 0.0}
- {length_m: 0.832, terrain: 3, slope_deg: 7.5}
