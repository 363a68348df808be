# generated: exoter courses generate --seed 23 (course 52)
name: gen-s23-0052
start_x_m: -0.5
segments:
- {length_m: 1.217, terrain: 4, slope_deg: 0.0}
- {length_m: 0.626, terrain: 6, slope_deg: 0.5}
- {length_m: 0.583, terrain: 6, slope_deg: 0.0}
