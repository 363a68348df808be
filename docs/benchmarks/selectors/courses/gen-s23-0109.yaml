# generated: exoter courses generate --seed 23 (course 109)
name: gen-s23-0109
start_x_m: -0.5
segments:
- {length_m: 1.168, terrain: 4, slope_deg: 8.0}
- {length_m: 0.926, terrain: 3, slope_deg: 12.0}
