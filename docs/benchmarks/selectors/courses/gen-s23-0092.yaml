# generated: exoter courses generate --seed 23 (course 92)
name: gen-s23-0092
start_x_m: -0.5
segments:
- {length_m: 0.955, terrain: 1, slope_deg: 0.0}
- {length_m: 0.971, terrain: 3, slope_deg: 11.0}
- {length_m: 0.935, terrain: 2, slope_deg: 9.5}
- {length_m: 0.867, terrain: 1, slope_deg: 5.5}
