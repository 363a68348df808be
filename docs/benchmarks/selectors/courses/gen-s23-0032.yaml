# generated: exoter courses generate --seed 23 (course 32)
name: gen-s23-0032
start_x_m: -0.5
segments:
- {length_m: 1.158, terrain: 2, slope_deg: 0.0}
- {length_m: 0.718, terrain: 3, slope_deg: 2.0}
- {length_m: 0.761, terrain: 4, slope_deg: 6.5}
- {length_m: 0.602, terrain: 1, slope_deg: 1.5}
