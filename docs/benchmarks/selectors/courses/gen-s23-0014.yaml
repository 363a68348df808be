# generated: exoter courses generate --seed 23 (course 14)
name: gen-s23-0014
start_x_m: -0.5
segments:
- {length_m: 1.104, terrain: 3, slope_deg: 9.5}
- {length_m: 0.557, terrain: 6, slope_deg: 2.5}
