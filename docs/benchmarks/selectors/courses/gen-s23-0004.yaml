# generated: exoter courses generate --seed 23 (course 4)
name: gen-s23-0004
start_x_m: -0.5
segments:
- {length_m: 0.977, terrain: 1, slope_deg: 6.0}
- {length_m: 0.763, terrain: 5, slope_deg: 4.0}
- {length_m: 0.819, terrain: 2, slope_deg: 0.0}
- {length_m: 0.811, terrain: 1, slope_deg: 0.0}
