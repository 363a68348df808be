# generated: exoter courses generate --seed 23 (course 30)
name: gen-s23-0030
start_x_m: -0.5
segments:
- {length_m: 1.178, terrain: 4, slope_deg: 0.0}
- {length_m: 0.551, terrain: 3, slope_deg: 10.0}
