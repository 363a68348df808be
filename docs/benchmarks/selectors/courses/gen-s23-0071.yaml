# generated: exoter courses generate --seed 23 (course 71)
name: gen-s23-0071
start_x_m: -0.5
segments:
- {length_m: 1.023, terrain: 5, slope_deg: 5.0}
- {length_m: 0.515, terrain: 1, slope_deg: 0.0}
