# generated: exoter courses generate --seed 23 (course 2)
name: gen-s23-0002
start_x_m: -0.5
segments:
- {length_m: 1.163, terrain: 1, slope_deg: 0.0}
- {length_m: 0.786, terrain: 2, slope_deg: 3.5}
