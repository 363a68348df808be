# generated: exoter courses generate --seed 23 (course 177)
name: gen-s23-0177
start_x_m: -0.5
segments:
- {length_m: 1.19, terrain: 3, slope_deg: 3.5}
- {length_m: 0.546, terrain: 1, slope_deg: 1.0}
- {length_m: 0.529, terrain: 3, slope_deg: 2.0}
