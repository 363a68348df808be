# generated: exoter courses generate --seed 23 (course 145)
name: gen-s23-0145
start_x_m: -0.5
segments:
- {length_m: 1.202, terrain: 2, slope_deg: 7.5}
- {length_m: 0.626, terrain: 5, slope_deg: 0.0}
- {length_m: 0.731, terrain: 4, slope_deg: 6.5}
- {length_m: 0.834, terrain: 2, slope_deg: 1.0}
