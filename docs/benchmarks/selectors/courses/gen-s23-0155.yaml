# generated: exoter courses generate --seed 23 (course 155)
name: gen-s23-0155
start_x_m: -0.5
segments:
- {length_m: 1.235, terrain: 5, slope_deg: 0.0}
- {length_m: 0.955, terrain: 1, slope_deg: 0.0}
- {length_m: 0.826, terrain: 5, slope_deg: 3.5}
