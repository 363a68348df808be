# generated: exoter courses generate --seed 23 (course 139)
name: gen-s23-0139
start_x_m: -0.5
segments:
- {length_m: 1.266, terrain: 6, slope_deg: 0.0}
- {length_m: 0.777, terrain: 1, slope_deg: 3.0}
- {length_m: 0.762, terrain: 6, slope_deg: 1.5}
- {length_m: 0.792, terrain: 5, slope_deg: 1.5}
