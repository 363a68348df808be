# generated: exoter courses generate --seed 23 (course 15)
name: gen-s23-0015
start_x_m: -0.5
segments:
- {length_m: 1.012, terrain: 1, slope_deg: 0.0}
- {length_m: 0.819, terrain: 2, slope_deg: 10.5}
