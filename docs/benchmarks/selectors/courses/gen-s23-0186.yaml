# generated: exoter courses generate --seed 23 (course 186)
name: gen-s23-0186
start_x_m: -0.5
segments:
- {length_m: 1.195, terrain: 4, slope_deg: 3.0}
- {length_m: 0.701, terrain: 6, slope_deg: 3.0}
