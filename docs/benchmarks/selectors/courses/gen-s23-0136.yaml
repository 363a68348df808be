# generated: exoter courses generate --seed 23 (course 136)
name: gen-s23-0136
start_x_m: -0.5
segments:
- {length_m: 1.119, terrain: 6, slope_deg: 1.0}
- {length_m: 0.765, terrain: 5, slope_deg: 5.0}
- {length_m: 0.536, terrain: 1, slope_deg: 10.0}
- {length_m: 0.956, terrain: 2, slope_deg: 10.5}
