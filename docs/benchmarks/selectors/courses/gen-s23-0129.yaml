# generated: exoter courses generate --seed 23 (course 129)
name: gen-s23-0129
start_x_m: -0.5
segments:
- {length_m: 1.045, terrain: 3, slope_deg: 7.0}
- {length_m: 0.942, terrain: 3, slope_deg: 0.0}
