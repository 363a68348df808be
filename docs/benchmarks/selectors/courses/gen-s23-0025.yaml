# generated: exoter courses generate --seed 23 (course 25)
name: gen-s23-0025
start_x_m: -0.5
segments:
- {length_m: 1.299, terrain: 1, slope_deg: 11.5}
- {length_m: 0.558, terrain: 6, slope_deg: 1.0}
- {length_m: 0.871, terrain: 6, slope_deg: 2.0}
