# generated: exoter courses generate --seed 23 (course 1)
name: gen-s23-0001
start_x_m: -0.5
segments:
- {length_m: 1.143, terrain: 5, slope_deg: 0.0}
- {length_m: 0.592, terrain: 4, slope_deg: 2.0}
- {length_m: 0.971, terrain: 1, slope_deg: 0.0}
- {length_m: 0.576, terrain: 2, slope_deg: 3.0}
