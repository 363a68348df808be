# generated: exoter courses generate --seed 23 (course 147)
name: gen-s23-0147
start_x_m: -0.5
segments:
- {length_m: 1.291, terrain: 3, slope_deg: 4.5}
- {length_m: 0.688, terrain: 1, slope_deg: 5.0}
- {length_m: 0.814, terrain: 1, slope_deg: 7.5}
- {length_m: 0.928, terrain: 2, slope_deg: 0.0}
