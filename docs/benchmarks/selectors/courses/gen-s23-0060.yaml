# generated: exoter courses generate --seed 23 (course 60)
name: gen-s23-0060
start_x_m: -0.5
segments:
- {length_m: 1.152, terrain: 4, slope_deg: 2.5}
- {length_m: 0.682, terrain: 2, slope_deg: 0.0}
- {length_m: 0.531, terrain: 3, slope_deg: 10.0}
