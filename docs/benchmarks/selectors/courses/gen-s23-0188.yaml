# generated: exoter courses generate --seed 23 (course 188)
name: gen-s23-0188
start_x_m: -0.5
segments:
- {length_m: 1.241, terrain: 5, slope_deg: 5.5}
- {length_m: 0.81, terrain: 2, slope_deg: 6.0}
- {length_m: 0.658, terrain: 6, slope_deg: 0.0}
