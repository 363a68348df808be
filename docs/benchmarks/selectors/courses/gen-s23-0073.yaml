# generated: exoter courses generate --seed 23 (course 73)
name: gen-s23-0073
start_x_m: -0.5
segments:
- {length_m: 1.104, terrain: 2, slope_deg: 0.0}
- {length_m: 0.52, terrain: 1, slope_deg: 4.5}
- {length_m: 0.98, terrain: 3, slope_deg: 11.0}
- {length_m: 0.614, terrain: 1, slope_deg: 5.5}
