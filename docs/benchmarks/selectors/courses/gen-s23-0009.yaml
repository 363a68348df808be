# generated: exoter courses generate --seed 23 (course 9)
name: gen-s23-0009
start_x_m: -0.5
segments:
- {length_m: 1.029, terrain: 6, slope_deg: 1.0}
- {length_m: 0.95, terrain: 4, slope_deg: 1.0}
- {length_m: 0.95, terrain: 1, slope_deg: 2.5}
- {length_m: 0.527, terrain: 5, slope_deg: 2.5}
