# generated: exoter courses generate --seed 23 (course 90)
name: gen-s23-0090
start_x_m: -0.5
segments:
- {length_m: 1.014, terrain: 6, slope_deg: 0.0}
- {length_m: 0.904, terrain: 5, slope_deg: 5.0}
