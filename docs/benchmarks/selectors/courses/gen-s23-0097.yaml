# generated: exoter courses generate --seed 23 (course 97)
name: gen-s23-0097
start_x_m: -0.5
segments:
- {length_m: 1.281, terrain: 3, slope_deg: 0.0}
- {length_m: 0.665, terrain: 1, slope_deg: 7.0}
