# generated: exoter courses generate --seed 23 (course 171)
name: gen-s23-0171
start_x_m: -0.5
segments:
- {length_m: 1.243, terrain: 5, slope_deg: 0.0}
- {length_m: 0.983, terrain: 4, slope_deg: 8.5}
