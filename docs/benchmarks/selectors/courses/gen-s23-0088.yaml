# generated: exoter courses generate --seed 23 (course 88)
name: gen-s23-0088
start_x_m: -0.5
segments:
- {length_m: 1.073, terrain: 6, slope_deg: 2.0}
- {length_m: 0.585, terrain: 2, slope_deg: 0.5}
