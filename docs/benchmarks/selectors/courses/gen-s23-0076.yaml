# generated: exoter courses generate --seed 23 (course 76)
name: gen-s23-0076
start_x_m: -0.5
segments:
- {length_m: 1.189, terrain: 2, slope_deg: 7.5}
- {length_m: 0.599, terrain: 2, slope_deg: 0.0}
- {length_m: 0.882, terrain: 2, slope_deg: 6.0}
