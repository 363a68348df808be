# generated: exoter courses generate --seed 23 (course 21)
name: gen-s23-0021
start_x_m: -0.5
segments:
- {length_m: 1.297, terrain: 1, slope_deg: 4.5}
- {length_m: 0.557, terrain: 6, slope_deg: 2.0}
- {length_m: 0.872, terrain: 3, slope_deg: 0.0}
