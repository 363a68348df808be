# generated: exoter courses generate --seed 23 (course 176)
name: gen-s23-0176
start_x_m: -0.5
segments:
- {length_m: 1.247, terrain: 1, slope_deg: 0.0}
- {length_m: 0.771, terrain: 3, slope_deg: 1.5}
