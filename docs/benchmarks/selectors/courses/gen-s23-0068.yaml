# generated: exoter courses generate --seed 23 (course 68)
name: gen-s23-0068
start_x_m: -0.5
segments:
- {length_m: 1.189, terrain: 3, slope_deg: 0.0}
- {length_m: 0.754, terrain: 5, slope_deg: 1.5}
- {length_m: 0.584, terrain: 6, slope_deg: 2.5}
