# generated: exoter courses generate --seed 23 (course 33)
name: gen-s23-0033
start_x_m: -0.5
segments:
- {length_m: 1.25, terrain: 2, slope_deg: 7.5}
- {length_m: 0.679, terrain: 5, slope_deg: 4.0}
- {length_m: 0.61, terrain: 6, slope_deg: 1.5}
- {length_m: 0.568, terrain: 2, slope_deg: 0.0}
