# generated: exoter courses generate --seed 23 (course 127)
name: gen-s23-0127
start_x_m: -0.5
segments:
- {length_m: 1.012, terrain: 4, slope_deg: 7.0}
- {length_m: 0.903, terrain: 3, slope_deg: 5.5}
- {length_m: 0.541, terrain: 6, slope_deg: 3.0}
