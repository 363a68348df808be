# The main job's course (make demo): hard flat ground, loose soil, a slope on the same
# loose soil, hard ground again. On this course each mode is needed: in the BLM table
# (config/blm_table.yaml) normal driving is the cheaper mode on terrains 1 and 5 flat, and
# the only one that stalls on terrain 5 at 6 deg, where wheel walking still climbs.
# Segments in order along +x; the rover starts at x = 0 (start_x_m = -1.0, so it stands
# 1 m into the first segment); the course ends at x = 6.0 m.
name: demo
start_x_m: -1.0
segments:
  - {length_m: 2.0, terrain: 1, slope_deg: 0.0}
  - {length_m: 1.5, terrain: 5, slope_deg: 0.0}
  - {length_m: 1.5, terrain: 5, slope_deg: 6.0}
  - {length_m: 2.0, terrain: 1, slope_deg: 0.0}
