# generated: exoter courses generate --seed 23 (course 19)
name: gen-s23-0019
start_x_m: -0.5
segments:
- {length_m: 1.179, terrain: 3, slope_deg: 4.5}
- {length_m: 0.651, terrain: 2, slope_deg: 0.0}
- {length_m: 0.504, terrain: 2, slope_deg: 5.5}
