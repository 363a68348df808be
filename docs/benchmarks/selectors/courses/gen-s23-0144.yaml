# generated: exoter courses generate --seed 23 (course 144)
name: gen-s23-0144
start_x_m: -0.5
segments:
- {length_m: 1.062, terrain: 1, slope_deg: 0.0}
- {length_m: 0.726, terrain: 6, slope_deg: 3.0}
