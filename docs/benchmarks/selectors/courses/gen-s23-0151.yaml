# generated: exoter courses generate --seed 23 (course 151)
name: gen-s23-0151
start_x_m: -0.5
segments:
- {length_m: 1.266, terrain: 5, slope_deg: 2.5}
- {length_m: 0.93, terrain: 6, slope_deg: 0.0}
- {length_m: 0.579, terrain: 1, slope_deg: 7.0}
- {length_m: 0.544, terrain: 5, slope_deg: 2.0}
