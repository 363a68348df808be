# generated: exoter courses generate --seed 23 (course 168)
name: gen-s23-0168
start_x_m: -0.5
segments:
- {length_m: 1.236, terrain: 6, slope_deg: 1.5}
- {length_m: 0.658, terrain: 6, slope_deg: 2.0}
- {length_m: 0.603, terrain: 6, slope_deg: 0.5}
- {length_m: 0.944, terrain: 2, slope_deg: 0.0}
