# generated: exoter courses generate --seed 23 (course 198)
name: gen-s23-0198
start_x_m: -0.5
segments:
- {length_m: 1.175, terrain: 4, slope_deg: 0.0}
- {length_m: 0.728, terrain: 5, slope_deg: 3.0}
