# generated: exoter courses generate --seed 23 (course 169)
name: gen-s23-0169
start_x_m: -0.5
segments:
- {length_m: 1.07, terrain: 6, slope_deg: 0.5}
- {length_m: 0.935, terrain: 2, slope_deg: 1.5}
- {length_m: 0.656, terrain: 2, slope_deg: 0.0}
- {length_m: 0.515, terrain: 3, slope_deg: 1.5}
