# generated: exoter courses generate --seed 23 (course 69)
name: gen-s23-0069
start_x_m: -0.5
segments:
- {length_m: 1.059, terrain: 6, slope_deg: 1.5}
- {length_m: 0.758, terrain: 3, slope_deg: 0.0}
