# generated: exoter courses generate --seed 23 (course 150)
name: gen-s23-0150
start_x_m: -0.5
segments:
- {length_m: 1.089, terrain: 3, slope_deg: 1.0}
- {length_m: 0.975, terrain: 6, slope_deg: 2.0}
