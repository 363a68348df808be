# generated: exoter courses generate --seed 23 (course 163)
name: gen-s23-0163
start_x_m: -0.5
segments:
- {length_m: 1.072, terrain: 4, slope_deg: 6.5}
- {length_m: 0.865, terrain: 3, slope_deg: 2.5}
