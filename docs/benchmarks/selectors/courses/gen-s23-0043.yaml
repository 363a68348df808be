# generated: exoter courses generate --seed 23 (course 43)
name: gen-s23-0043
start_x_m: -0.5
segments:
- {length_m: 1.178, terrain: 1, slope_deg: 11.5}
- {length_m: 0.639, terrain: 3, slope_deg: 7.0}
- {length_m: 0.547, terrain: 5, slope_deg: 5.0}
- {length_m: 0.878, terrain: 4, slope_deg: 6.5}
