# generated: exoter courses generate --seed 23 (course 74)
name: gen-s23-0074
start_x_m: -0.5
segments:
- {length_m: 1.26, terrain: 1, slope_deg: 0.0}
- {length_m: 0.937, terrain: 1, slope_deg: 1.5}
- {length_m: 0.783, terrain: 1, slope_deg: 3.5}
- {length_m: 0.884, terrain: 2, slope_deg: 0.5}
