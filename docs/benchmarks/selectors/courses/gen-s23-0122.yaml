# generated: exoter courses generate --seed 23 (course 122)
name: gen-s23-0122
start_x_m: -0.5
segments:
- {length_m: 1.215, terrain: 5, slope_deg: 5.0}
- {length_m: 0.791, terrain: 4, slope_deg: 5.5}
- {length_m: 0.795, terrain: 5, slope_deg: 0.0}
- {length_m: 0.899, terrain: 6, slope_deg: 2.5}
