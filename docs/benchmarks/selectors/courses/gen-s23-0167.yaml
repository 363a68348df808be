# generated: exoter courses generate --seed 23 (course 167)
name: gen-s23-0167
start_x_m: -0.5
segments:
- {length_m: 1.269, terrain: 6, slope_deg: 1.0}
- {length_m: 0.518, terrain: 3, slope_deg: 8.5}
