# generated: exoter courses generate --seed 23 (course 160)
name: gen-s23-0160
start_x_m: -0.5
segments:
- {length_m: 1.29, terrain: 3, slope_deg: 12.0}
- {length_m: 0.536, terrain: 6, slope_deg: 0.0}
- {length_m: 0.929, terrain: 3, slope_deg: 3.5}
- {length_m: 0.895, terrain: 3, slope_deg: 10.5}
