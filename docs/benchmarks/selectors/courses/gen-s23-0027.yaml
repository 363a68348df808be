# generated: exoter courses generate --seed 23 (course 27)
name: gen-s23-0027
start_x_m: -0.5
segments:
- {length_m: 1.205, terrain: 6, slope_deg: 2.5}
- {length_m: 0.538, terrain: 2, slope_deg: 5.5}
- {length_m: 0.941, terrain: 3, slope_deg: 4.0}
