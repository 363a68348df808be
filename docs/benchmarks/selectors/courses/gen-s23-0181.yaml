# generated: exoter courses generate --seed 23 (course 181)
name: gen-s23-0181
start_x_m: -0.5
segments:
- {length_m: 1.266, terrain: 3, slope_deg: 0.0}
- {length_m: 0.61, terrain: 4, slope_deg: 0.0}
- {length_m: 0.689, terrain: 4, slope_deg: 7.5}
- {length_m: 0.551, terrain: 3, slope_deg: 2.5}
