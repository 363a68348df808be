# generated: exoter courses generate --seed 23 (course 194)
name: gen-s23-0194
start_x_m: -0.5
segments:
- {length_m: 1.151, terrain: 1, slope_deg: 0.0}
- {length_m: 0.655, terrain: 4, slope_deg: 0.0}
