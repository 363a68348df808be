# generated: exoter courses generate --seed 23 (course 42)
name: gen-s23-0042
start_x_m: -0.5
segments:
- {length_m: 0.994, terrain: 3, slope_deg: 8.5}
- {length_m: 0.97, terrain: 2, slope_deg: 4.0}
