# generated: exoter courses generate --seed 23 (course 152)
name: gen-s23-0152
start_x_m: -0.5
segments:
- {length_m: 0.99, terrain: 4, slope_deg: 4.5}
- {length_m: 0.766, terrain: 3, slope_deg: 7.5}
- {length_m: 0.628, terrain: 5, slope_deg: 2.5}
