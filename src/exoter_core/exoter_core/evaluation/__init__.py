"""Evaluation: what judges the rover and never runs on it: the campaigns, calibration, audits
and sweeps, the ground-truth slip, the baselines (oracle, plan), in-process runs and
traverses, generated courses and the selector benchmark."""
