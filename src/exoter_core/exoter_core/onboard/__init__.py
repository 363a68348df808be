"""The onboard software: what would run on the rover (planning, estimation, selection). It
sees only the sensors' readings, the rover's description and the shared leaves, never the
world or the evaluation (tests/test_package_dependencies.py)."""
