# generated: exoter courses generate --seed 23 (course 53)
name: gen-s23-0053
start_x_m: -0.5
segments:
- {length_m: 1.245, terrain: 1, slope_deg: 0.0}
- {length_m: 0.992, terrain: 6, slope_deg: 0.0}
