# generated: exoter courses generate --seed 23 (course 137)
name: gen-s23-0137
start_x_m: -0.5
segments:
- {length_m: 0.975, terrain: 6, slope_deg: 1.5}
- {length_m: 0.645, terrain: 4, slope_deg: 3.0}
- {length_m: 0.944, terrain: 3, slope_deg: 11.5}
