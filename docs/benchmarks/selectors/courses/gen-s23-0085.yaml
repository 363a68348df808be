# generated: exoter courses generate --seed 23 (course 85)
name: gen-s23-0085
start_x_m: -0.5
segments:
- {length_m: 1.108, terrain: 1, slope_deg: 10.5}
- {length_m: 0.888, terrain: 3, slope_deg: 0.0}
