# generated: exoter courses generate --seed 23 (course 128)
name: gen-s23-0128
start_x_m: -0.5
segments:
- {length_m: 1.196, terrain: 5, slope_deg: 4.5}
- {length_m: 0.623, terrain: 5, slope_deg: 3.0}
- {length_m: 0.561, terrain: 6, slope_deg: 1.5}
