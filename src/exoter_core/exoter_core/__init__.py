"""ROS-free core of the ExoTeR onboard-software emulator (plain Python + numpy, pybullet for
the multibody dynamics; no rclpy: the node packages wrap these modules).

The folders are the map, split along the boundary this project is about, what the onboard
software may see against what only the simulation knows:

* :mod:`.world`: the simulation (pybullet, soil, drives, compiled step, ground, course, scene);
* :mod:`.sensors`: the sensor models, and the readings they give the onboard software;
* :mod:`.onboard`: what would run on the rover: :mod:`.onboard.planning`,
  :mod:`.onboard.estimation`, :mod:`.onboard.selection`;
* :mod:`.evaluation`: campaigns, calibration, audits, ground truth, baselines, in-process runs
  and traverses, the selector benchmark;
* the shared leaves, known to both sides: :mod:`.config` (the project's YAML files),
  :mod:`.rover_model` (the rover's description), :mod:`.centreline` (a course's path),
  :mod:`.geometry`, :mod:`.cost` (what a mode costs), :mod:`.metrics` (the paper's run
  metrics), :mod:`.protocols` (the paper's protocols) and :mod:`.palette`.

``onboard`` imports only itself, the shared leaves and the sensors' reading types; ``world``
and ``sensors`` never import ``onboard`` or ``evaluation`` (tests/test_package_dependencies.py).
"""
