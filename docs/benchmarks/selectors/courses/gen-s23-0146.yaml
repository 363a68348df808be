# generated: exoter courses generate --seed 23 (course 146)
name: gen-s23-0146
start_x_m: -0.5
segments:
- {length_m: 1.034, terrain: 2, slope_deg: 0.0}
- {length_m: 0.547, terrain: 5, slope_deg: 0.0}
