# generated: exoter courses generate --seed 23 (course 67)
name: gen-s23-0067
start_x_m: -0.5
segments:
- {length_m: 1.017, terrain: 2, slope_deg: 0.0}
- {length_m: 0.764, terrain: 2, slope_deg: 10.5}
- {length_m: 0.741, terrain: 5, slope_deg: 6.0}
