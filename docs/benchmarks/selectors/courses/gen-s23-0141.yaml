# generated: exoter courses generate --seed 23 (course 141)
name: gen-s23-0141
start_x_m: -0.5
segments:
- {length_m: 1.164, terrain: 4, slope_deg: 0.0}
- {length_m: 0.953, terrain: 2, slope_deg: 3.0}
- {length_m: 0.688, terrain: 6, slope_deg: 2.0}
