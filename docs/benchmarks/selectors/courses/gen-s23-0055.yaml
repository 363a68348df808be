# generated: exoter courses generate --seed 23 (course 55)
name: gen-s23-0055
start_x_m: -0.5
segments:
- {length_m: 1.253, terrain: 2, slope_deg: 8.5}
- {length_m: 0.719, terrain: 1, slope_deg: 0.0}
- {length_m: 0.834, terrain: 5, slope_deg: 4.5}
