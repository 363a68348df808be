# generated: exoter courses generate --seed 23 (course 78)
name: gen-s23-0078
start_x_m: -0.5
segments:
- {length_m: 1.062, terrain: 4, slope_deg: 0.5}
- {length_m: 0.915, terrain: 3, slope_deg: 0.0}
