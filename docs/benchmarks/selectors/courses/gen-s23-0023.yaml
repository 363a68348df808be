# generated: exoter courses generate --seed 23 (course 23)
name: gen-s23-0023
start_x_m: -0.5
segments:
- {length_m: 1.096, terrain: 1, slope_deg: 0.0}
- {length_m: 0.871, terrain: 5, slope_deg: 3.0}
