# generated: exoter courses generate --seed 23 (course 36)
name: gen-s23-0036
start_x_m: -0.5
segments:
- {length_m: 0.969, terrain: 4, slope_deg: 6.0}
- {length_m: 0.691, terrain: 4, slope_deg: 0.0}
- {length_m: 0.714, terrain: 1, slope_deg: 1.0}
- {length_m: 0.829, terrain: 6, slope_deg: 0.0}
