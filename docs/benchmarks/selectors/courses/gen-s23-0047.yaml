# generated: exoter courses generate --seed 23 (course 47)
name: gen-s23-0047
start_x_m: -0.5
segments:
- {length_m: 1.193, terrain: 6, slope_deg: 2.0}
- {length_m: 0.719, terrain: 3, slope_deg: 0.0}
