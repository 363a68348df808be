# generated: exoter courses generate --seed 23 (course 96)
name: gen-s23-0096
start_x_m: -0.5
segments:
- {length_m: 1.085, terrain: 6, slope_deg: 1.5}
- {length_m: 0.819, terrain: 5, slope_deg: 0.0}
- {length_m: 0.919, terrain: 5, slope_deg: 2.0}
