# generated: exoter courses generate --seed 23 (course 173)
name: gen-s23-0173
start_x_m: -0.5
segments:
- {length_m: 1.242, terrain: 1, slope_deg: 0.0}
- {length_m: 0.683, terrain: 3, slope_deg: 2.5}
- {length_m: 0.784, terrain: 2, slope_deg: 0.5}
