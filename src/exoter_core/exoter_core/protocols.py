"""The paper's experimental protocols (Section 5), as constants shared by the campaigns
and the command line (importing this module imports no simulator)."""

from __future__ import annotations

# Section 5.2, Table 5: slip estimation in wheel walking
SLIP_SPEED_FACTORS = (1.0, 1.25, 1.5, 1.75, 2.0, 3.0, 4.0, 5.0)
SLIP_RUN_S = 20.6
# every 3rd full step accelerated: the accelerated steps alternate sides (ours, the paper is
# silent); the shipped config/slip_correction.yaml was fitted with it
SLIP_ACCELERATED_EVERY = 3

# Section 5.1, Figs. 9-12: mode comparison
MODE_SLOPES_DEG = (0.0, 3.0, 6.0, 9.0, 12.0)
MODE_REPS = 5
MODE_RUN_S = 17.0
STUCK_SPEED_MPS = 0.002  # < 2.5 % of the planned 0.08 m/s (3.4 cm in 17 s): stopped
