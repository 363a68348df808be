# generated: exoter courses generate --seed 23 (course 24)
name: gen-s23-0024
start_x_m: -0.5
segments:
- {length_m: 1.057, terrain: 1, slope_deg: 5.5}
- {length_m: 0.719, terrain: 4, slope_deg: 1.0}
- {length_m: 0.6, terrain: 6, slope_deg: 0.0}
