# generated: exoter courses generate --seed 23 (course 45)
name: gen-s23-0045
start_x_m: -0.5
segments:
- {length_m: 1.011, terrain: 5, slope_deg: 5.5}
- {length_m: 0.864, terrain: 6, slope_deg: 1.5}
- {length_m: 0.542, terrain: 5, slope_deg: 5.5}
- {length_m: 0.995, terrain: 5, slope_deg: 2.5}
