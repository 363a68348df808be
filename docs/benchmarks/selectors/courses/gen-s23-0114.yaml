# generated: exoter courses generate --seed 23 (course 114)
name: gen-s23-0114
start_x_m: -0.5
segments:
- {length_m: 1.125, terrain: 2, slope_deg: 0.0}
- {length_m: 0.97, terrain: 2, slope_deg: 0.5}
- {length_m: 0.631, terrain: 3, slope_deg: 6.0}
- {length_m: 0.656, terrain: 2, slope_deg: 0.0}
