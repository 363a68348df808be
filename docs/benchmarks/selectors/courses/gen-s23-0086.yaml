# generated: exoter courses generate --seed 23 (course 86)
name: gen-s23-0086
start_x_m: -0.5
segments:
- {length_m: 0.966, terrain: 6, slope_deg: 3.0}
- {length_m: 0.966, terrain: 1, slope_deg: 0.0}
- {length_m: 0.512, terrain: 3, slope_deg: 7.5}
- {length_m: 0.624, terrain: 5, slope_deg: 0.0}
