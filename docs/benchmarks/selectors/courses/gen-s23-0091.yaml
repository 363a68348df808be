# generated: exoter courses generate --seed 23 (course 91)
name: gen-s23-0091
start_x_m: -0.5
segments:
- {length_m: 0.986, terrain: 5, slope_deg: 1.0}
- {length_m: 0.618, terrain: 4, slope_deg: 0.0}
