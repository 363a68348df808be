# generated: exoter courses generate --seed 23 (course 46)
name: gen-s23-0046
start_x_m: -0.5
segments:
- {length_m: 0.967, terrain: 5, slope_deg: 2.0}
- {length_m: 0.818, terrain: 1, slope_deg: 0.0}
- {length_m: 0.636, terrain: 2, slope_deg: 3.0}
