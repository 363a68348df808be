# generated: exoter courses generate --seed 23 (course 162)
name: gen-s23-0162
start_x_m: -0.5
segments:
- {length_m: 1.068, terrain: 4, slope_deg: 1.0}
- {length_m: 0.81, terrain: 3, slope_deg: 0.0}
