# generated: exoter courses generate --seed 23 (course 161)
name: gen-s23-0161
start_x_m: -0.5
segments:
- {length_m: 1.269, terrain: 5, slope_deg: 5.5}
- {length_m: 0.618, terrain: 4, slope_deg: 1.5}
