# generated: exoter courses generate --seed 23 (course 187)
name: gen-s23-0187
start_x_m: -0.5
segments:
- {length_m: 1.03, terrain: 5, slope_deg: 3.5}
- {length_m: 0.818, terrain: 2, slope_deg: 0.0}
- {length_m: 0.921, terrain: 5, slope_deg: 0.0}
