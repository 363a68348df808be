# generated: exoter courses generate --seed 23 (course 126)
name: gen-s23-0126
start_x_m: -0.5
segments:
- {length_m: 1.282, terrain: 3, slope_deg: 8.5}
- {length_m: 0.96, terrain: 2, slope_deg: 0.0}
