# generated: exoter courses generate --seed 23 (course 41)
name: gen-s23-0041
start_x_m: -0.5
segments:
- {length_m: 1.113, terrain: 3, slope_deg: 2.5}
- {length_m: 0.937, terrain: 1, slope_deg: 0.0}
