# generated: exoter courses generate --seed 23 (course 37)
name: gen-s23-0037
start_x_m: -0.5
segments:
- {length_m: 1.242, terrain: 5, slope_deg: 0.0}
- {length_m: 0.705, terrain: 1, slope_deg: 11.0}
- {length_m: 0.938, terrain: 2, slope_deg: 2.5}
