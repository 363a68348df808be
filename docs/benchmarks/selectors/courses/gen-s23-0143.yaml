# generated: exoter courses generate --seed 23 (course 143)
name: gen-s23-0143
start_x_m: -0.5
segments:
- {length_m: 1.111, terrain: 6, slope_deg: 2.5}
- {length_m: 0.566, terrain: 5, slope_deg: 0.0}
