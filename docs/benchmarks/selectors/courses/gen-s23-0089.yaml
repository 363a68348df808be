# generated: exoter courses generate --seed 23 (course 89)
name: gen-s23-0089
start_x_m: -0.5
segments:
- {length_m: 1.06, terrain: 6, slope_deg: 0.0}
- {length_m: 0.985, terrain: 5, slope_deg: 2.0}
- {length_m: 0.946, terrain: 2, slope_deg: 11.5}
