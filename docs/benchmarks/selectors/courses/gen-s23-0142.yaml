# generated: exoter courses generate --seed 23 (course 142)
name: gen-s23-0142
start_x_m: -0.5
segments:
- {length_m: 1.29, terrain: 2, slope_deg: 0.0}
- {length_m: 0.927, terrain: 6, slope_deg: 0.0}
