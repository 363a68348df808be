# generated: exoter courses generate --seed 23 (course 61)
name: gen-s23-0061
start_x_m: -0.5
segments:
- {length_m: 1.237, terrain: 4, slope_deg: 6.5}
- {length_m: 0.733, terrain: 5, slope_deg: 3.0}
