# generated: exoter courses generate --seed 23 (course 39)
name: gen-s23-0039
start_x_m: -0.5
segments:
- {length_m: 1.27, terrain: 6, slope_deg: 3.0}
- {length_m: 0.675, terrain: 5, slope_deg: 0.0}
- {length_m: 0.88, terrain: 4, slope_deg: 0.0}
