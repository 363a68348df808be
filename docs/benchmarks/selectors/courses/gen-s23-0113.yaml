# generated: exoter courses generate --seed 23 (course 113)
name: gen-s23-0113
start_x_m: -0.5
segments:
- {length_m: 1.101, terrain: 5, slope_deg: 0.0}
- {length_m: 0.659, terrain: 3, slope_deg: 0.0}
- {length_m: 0.944, terrain: 1, slope_deg: 0.0}
- {length_m: 0.668, terrain: 3, slope_deg: 5.0}
