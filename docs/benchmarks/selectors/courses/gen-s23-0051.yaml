# generated: exoter courses generate --seed 23 (course 51)
name: gen-s23-0051
start_x_m: -0.5
segments:
- {length_m: 1.221, terrain: 2, slope_deg: 9.5}
- {length_m: 0.578, terrain: 6, slope_deg: 1.0}
- {length_m: 0.877, terrain: 2, slope_deg: 4.5}
