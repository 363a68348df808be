"""`exoter bench`: the simulation in-process, the sim + planner graph over DDS, the recorder."""
