# generated: exoter courses generate --seed 23 (course 105)
name: gen-s23-0105
start_x_m: -0.5
segments:
- {length_m: 1.081, terrain: 5, slope_deg: 1.0}
- {length_m: 0.702, terrain: 5, slope_deg: 4.0}
- {length_m: 0.883, terrain: 5, slope_deg: 3.0}
- {length_m: 0.715, terrain: 5, slope_deg: 2.5}
