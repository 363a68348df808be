# generated: exoter courses generate --seed 23 (course 197)
name: gen-s23-0197
start_x_m: -0.5
segments:
- {length_m: 1.171, terrain: 4, slope_deg: 3.5}
- {length_m: 0.668, terrain: 1, slope_deg: 9.5}
