# generated: exoter courses generate --seed 23 (course 64)
name: gen-s23-0064
start_x_m: -0.5
segments:
- {length_m: 1.243, terrain: 2, slope_deg: 3.5}
- {length_m: 0.818, terrain: 4, slope_deg: 0.0}
- {length_m: 0.591, terrain: 4, slope_deg: 1.0}
