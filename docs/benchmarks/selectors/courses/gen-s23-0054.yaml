# generated: exoter courses generate --seed 23 (course 54)
name: gen-s23-0054
start_x_m: -0.5
segments:
- {length_m: 1.292, terrain: 5, slope_deg: 3.0}
- {length_m: 0.922, terrain: 3, slope_deg: 8.5}
