# generated: exoter courses generate --seed 23 (course 164)
name: gen-s23-0164
start_x_m: -0.5
segments:
- {length_m: 1.221, terrain: 4, slope_deg: 3.5}
- {length_m: 0.728, terrain: 5, slope_deg: 4.0}
