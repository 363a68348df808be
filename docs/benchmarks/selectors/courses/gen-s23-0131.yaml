# generated: exoter courses generate --seed 23 (course 131)
name: gen-s23-0131
start_x_m: -0.5
segments:
- {length_m: 1.296, terrain: 5, slope_deg: 5.0}
- {length_m: 0.755, terrain: 4, slope_deg: 0.0}
- {length_m: 0.729, terrain: 1, slope_deg: 0.0}
