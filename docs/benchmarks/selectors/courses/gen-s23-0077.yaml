# generated: exoter courses generate --seed 23 (course 77)
name: gen-s23-0077
start_x_m: -0.5
segments:
- {length_m: 1.133, terrain: 6, slope_deg: 0.5}
- {length_m: 0.73, terrain: 1, slope_deg: 0.0}
