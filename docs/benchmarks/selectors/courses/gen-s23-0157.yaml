# generated: exoter courses generate --seed 23 (course 157)
name: gen-s23-0157
start_x_m: -0.5
segments:
- {length_m: 1.018, terrain: 3, slope_deg: 8.5}
- {length_m: 0.592, terrain: 5, slope_deg: 0.0}
- {length_m: 0.544, terrain: 3, slope_deg: 6.5}
