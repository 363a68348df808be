# generated: exoter courses generate --seed 23 (course 44)
name: gen-s23-0044
start_x_m: -0.5
segments:
- {length_m: 1.289, terrain: 5, slope_deg: 4.0}
- {length_m: 0.663, terrain: 2, slope_deg: 6.0}
- {length_m: 0.936, terrain: 3, slope_deg: 4.0}
- {length_m: 0.534, terrain: 2, slope_deg: 9.0}
