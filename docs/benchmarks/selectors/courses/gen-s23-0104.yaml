# generated: exoter courses generate --seed 23 (course 104)
name: gen-s23-0104
start_x_m: -0.5
segments:
- {length_m: 1.219, terrain: 3, slope_deg: 1.0}
- {length_m: 0.716, terrain: 3, slope_deg: 8.5}
- {length_m: 0.605, terrain: 4, slope_deg: 5.0}
