# generated: exoter courses generate --seed 23 (course 135)
name: gen-s23-0135
start_x_m: -0.5
segments:
- {length_m: 0.954, terrain: 3, slope_deg: 0.0}
- {length_m: 0.84, terrain: 1, slope_deg: 0.0}
- {length_m: 0.513, terrain: 6, slope_deg: 2.5}
