# generated: exoter courses generate --seed 23 (course 11)
name: gen-s23-0011
start_x_m: -0.5
segments:
- {length_m: 1.018, terrain: 2, slope_deg: 0.0}
- {length_m: 0.799, terrain: 3, slope_deg: 3.5}
- {length_m: 0.797, terrain: 2, slope_deg: 0.0}
