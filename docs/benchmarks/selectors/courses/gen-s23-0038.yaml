# generated: exoter courses generate --seed 23 (course 38)
name: gen-s23-0038
start_x_m: -0.5
segments:
- {length_m: 1.01, terrain: 5, slope_deg: 0.5}
- {length_m: 0.925, terrain: 6, slope_deg: 0.0}
- {length_m: 0.94, terrain: 2, slope_deg: 0.0}
