# generated: exoter courses generate --seed 23 (course 175)
name: gen-s23-0175
start_x_m: -0.5
segments:
- {length_m: 1.039, terrain: 3, slope_deg: 0.0}
- {length_m: 0.518, terrain: 2, slope_deg: 11.0}
- {length_m: 0.612, terrain: 3, slope_deg: 0.5}
