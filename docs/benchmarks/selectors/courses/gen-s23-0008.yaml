# generated: exoter courses generate --seed 23 (course 8)
name: gen-s23-0008
start_x_m: -0.5
segments:
- {length_m: 1.239, terrain: 2, slope_deg: 1.5}
- {length_m: 0.975, terrain: 1, slope_deg: 0.0}
- {length_m: 0.768, terrain: 1, slope_deg: 5.0}
- {length_m: 0.717, terrain: 4, slope_deg: 0.5}
