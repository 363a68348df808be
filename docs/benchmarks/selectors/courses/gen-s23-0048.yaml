# generated: exoter courses generate --seed 23 (course 48)
name: gen-s23-0048
start_x_m: -0.5
segments:
- {length_m: 1.008, terrain: 4, slope_deg: 0.0}
- {length_m: 0.943, terrain: 6, slope_deg: 1.5}
- {length_m: 0.608, terrain: 3, slope_deg: 5.0}
