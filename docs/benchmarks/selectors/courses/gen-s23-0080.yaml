# generated: exoter courses generate --seed 23 (course 80)
name: gen-s23-0080
start_x_m: -0.5
segments:
- {length_m: 1.053, terrain: 3, slope_deg: 3.5}
- {length_m: 0.749, terrain: 2, slope_deg: 0.5}
