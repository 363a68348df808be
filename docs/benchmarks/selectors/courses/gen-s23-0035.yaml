# generated: exoter courses generate --seed 23 (course 35)
name: gen-s23-0035
start_x_m: -0.5
segments:
- {length_m: 1.252, terrain: 1, slope_deg: 0.0}
- {length_m: 0.783, terrain: 1, slope_deg: 2.0}
- {length_m: 0.918, terrain: 2, slope_deg: 6.5}
- {length_m: 0.985, terrain: 2, slope_deg: 0.0}
