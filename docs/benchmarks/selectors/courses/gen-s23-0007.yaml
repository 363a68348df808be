# generated: exoter courses generate --seed 23 (course 7)
name: gen-s23-0007
start_x_m: -0.5
segments:
- {length_m: 1.144, terrain: 3, slope_deg: 8.0}
- {length_m: 0.937, terrain: 6, slope_deg: 1.5}
