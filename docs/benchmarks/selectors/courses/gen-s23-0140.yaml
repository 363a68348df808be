# generated: exoter courses generate --seed 23 (course 140)
name: gen-s23-0140
start_x_m: -0.5
segments:
- {length_m: 0.984, terrain: 5, slope_deg: 5.0}
- {length_m: 0.581, terrain: 4, slope_deg: 3.0}
- {length_m: 0.89, terrain: 3, slope_deg: 0.5}
- {length_m: 0.811, terrain: 4, slope_deg: 0.0}
