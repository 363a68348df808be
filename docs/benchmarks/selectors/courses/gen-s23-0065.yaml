# generated: exoter courses generate --seed 23 (course 65)
name: gen-s23-0065
start_x_m: -0.5
segments:
- {length_m: 1.072, terrain: 6, slope_deg: 0.0}
- {length_m: 0.7, terrain: 2, slope_deg: 9.5}
