# generated: exoter courses generate --seed 23 (course 99)
name: gen-s23-0099
start_x_m: -0.5
segments:
- {length_m: 1.244, terrain: 4, slope_deg: 0.0}
- {length_m: 0.675, terrain: 5, slope_deg: 0.5}
