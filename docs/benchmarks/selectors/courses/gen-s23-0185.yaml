# generated: exoter courses generate --seed 23 (course 185)
name: gen-s23-0185
start_x_m: -0.5
segments:
- {length_m: 1.239, terrain: 4, slope_deg: 6.0}
- {length_m: 0.659, terrain: 1, slope_deg: 4.5}
