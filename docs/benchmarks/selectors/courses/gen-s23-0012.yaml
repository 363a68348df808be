# generated: exoter courses generate --seed 23 (course 12)
name: gen-s23-0012
start_x_m: -0.5
segments:
- {length_m: 1.166, terrain: 4, slope_deg: 3.5}
- {length_m: 0.994, terrain: 2, slope_deg: 0.5}
- {length_m: 0.896, terrain: 5, slope_deg: 0.0}
