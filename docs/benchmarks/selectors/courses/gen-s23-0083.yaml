# generated: exoter courses generate --seed 23 (course 83)
name: gen-s23-0083
start_x_m: -0.5
segments:
- {length_m: 1.009, terrain: 2, slope_deg: 6.0}
- {length_m: 0.994, terrain: 6, slope_deg: 0.0}
