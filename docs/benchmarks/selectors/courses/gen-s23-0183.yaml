# generated: exoter courses generate --seed 23 (course 183)
name: gen-s23-0183
start_x_m: -0.5
segments:
- {length_m: 1.104, terrain: 2, slope_deg: 6.5}
- {length_m: 0.542, terrain: 4, slope_deg: 0.0}
- {length_m: 0.916, terrain: 2, slope_deg: 0.0}
