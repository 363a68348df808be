# generated: exoter courses generate --seed 23 (course 174)
name: gen-s23-0174
start_x_m: -0.5
segments:
- {length_m: 1.029, terrain: 6, slope_deg: 0.0}
- {length_m: 0.91, terrain: 1, slope_deg: 4.0}
- {length_m: 0.645, terrain: 5, slope_deg: 0.0}
- {length_m: 0.839, terrain: 6, slope_deg: 2.0}
