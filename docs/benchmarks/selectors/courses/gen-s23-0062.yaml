# generated: exoter courses generate --seed 23 (course 62)
name: gen-s23-0062
start_x_m: -0.5
segments:
- {length_m: 1.178, terrain: 4, slope_deg: 0.0}
- {length_m: 0.512, terrain: 2, slope_deg: 8.5}
- {length_m: 0.912, terrain: 2, slope_deg: 2.0}
- {length_m: 0.73, terrain: 1, slope_deg: 10.5}
