# generated: exoter courses generate --seed 23 (course 18)
name: gen-s23-0018
start_x_m: -0.5
segments:
- {length_m: 1.119, terrain: 1, slope_deg: 1.0}
- {length_m: 0.909, terrain: 3, slope_deg: 0.0}
- {length_m: 0.767, terrain: 1, slope_deg: 8.5}
- {length_m: 0.598, terrain: 1, slope_deg: 2.5}
