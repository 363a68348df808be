# generated: exoter courses generate --seed 23 (course 182)
name: gen-s23-0182
start_x_m: -0.5
segments:
- {length_m: 0.982, terrain: 6, slope_deg: 2.5}
- {length_m: 0.701, terrain: 5, slope_deg: 5.0}
- {length_m: 0.76, terrain: 3, slope_deg: 6.5}
- {length_m: 0.895, terrain: 1, slope_deg: 2.5}
