# generated: exoter courses generate --seed 23 (course 138)
name: gen-s23-0138
start_x_m: -0.5
segments:
- {length_m: 1.296, terrain: 2, slope_deg: 0.0}
- {length_m: 0.775, terrain: 3, slope_deg: 4.0}
- {length_m: 0.646, terrain: 1, slope_deg: 1.5}
- {length_m: 0.646, terrain: 1, slope_deg: 11.0}
