# generated: exoter courses generate --seed 23 (course 189)
name: gen-s23-0189
start_x_m: -0.5
segments:
- {length_m: 1.039, terrain: 5, slope_deg: 5.5}
- {length_m: 0.665, terrain: 2, slope_deg: 8.0}
- {length_m: 0.711, terrain: 5, slope_deg: 3.5}
