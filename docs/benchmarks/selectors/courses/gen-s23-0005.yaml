# generated: exoter courses generate --seed 23 (course 5)
name: gen-s23-0005
start_x_m: -0.5
segments:
- {length_m: 1.266, terrain: 4, slope_deg: 0.0}
- {length_m: 0.542, terrain: 3, slope_deg: 3.5}
