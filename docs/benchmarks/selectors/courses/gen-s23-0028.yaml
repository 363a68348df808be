# generated: exoter courses generate --seed 23 (course 28)
name: gen-s23-0028
start_x_m: -0.5
segments:
- {length_m: 1.159, terrain: 2, slope_deg: 5.0}
- {length_m: 0.861, terrain: 2, slope_deg: 0.0}
- {length_m: 0.989, terrain: 4, slope_deg: 0.0}
