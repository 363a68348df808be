# generated: exoter courses generate --seed 23 (course 70)
name: gen-s23-0070
start_x_m: -0.5
segments:
- {length_m: 1.075, terrain: 4, slope_deg: 3.5}
- {length_m: 0.576, terrain: 4, slope_deg: 0.0}
