# generated: exoter courses generate --seed 23 (course 50)
name: gen-s23-0050
start_x_m: -0.5
segments:
- {length_m: 0.962, terrain: 4, slope_deg: 0.0}
- {length_m: 0.545, terrain: 2, slope_deg: 3.5}
- {length_m: 0.603, terrain: 1, slope_deg: 1.5}
