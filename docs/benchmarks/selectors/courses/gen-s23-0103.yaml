# generated: exoter courses generate --seed 23 (course 103)
name: gen-s23-0103
start_x_m: -0.5
segments:
- {length_m: 1.161, terrain: 3, slope_deg: 3.5}
- {length_m: 0.998, terrain: 1, slope_deg: 6.0}
