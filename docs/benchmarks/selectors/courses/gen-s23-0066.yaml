# generated: exoter courses generate --seed 23 (course 66)
name: gen-s23-0066
start_x_m: -0.5
segments:
- {length_m: 1.205, terrain: 5, slope_deg: 0.0}
- {length_m: 0.735, terrain: 5, slope_deg: 3.5}
- {length_m: 0.69, terrain: 6, slope_deg: 0.0}
- {length_m: 0.664, terrain: 1, slope_deg: 5.0}
