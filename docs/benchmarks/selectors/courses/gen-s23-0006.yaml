# generated: exoter courses generate --seed 23 (course 6)
name: gen-s23-0006
start_x_m: -0.5
segments:
- {length_m: 1.282, terrain: 6, slope_deg: 3.0}
- {length_m: 0.576, terrain: 3, slope_deg: 11.5}
- {length_m: 0.976, terrain: 1, slope_deg: 0.0}
- {length_m: 0.652, terrain: 3, slope_deg: 0.0}
