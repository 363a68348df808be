# generated: exoter courses generate --seed 23 (course 172)
name: gen-s23-0172
start_x_m: -0.5
segments:
- {length_m: 0.981, terrain: 1, slope_deg: 0.0}
- {length_m: 0.868, terrain: 5, slope_deg: 1.0}
