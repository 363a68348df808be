"""Scenario orchestration: the whole node graph as processes over DDS, one run per scenario.

* :mod:`.scenario`: scenario files (``config/scenarios/*.yaml``), loaded and validated.
* :mod:`.registry`: the nodes a scenario can start (package, executable, parameter file,
  what shows that a node is up) and the recorder.
* :mod:`.runner`: :func:`run_scenario` starts, follows and stops a run (and its baselines).
* :mod:`.observer`: the orchestrating process's rclpy node (follows the ground truth,
  /ground_truth/odom and /ground_truth/motor_currents, the estimates and the selector's
  decisions; sends events).
* :mod:`.summary`: :class:`RunResult` and ``summary.json``.
* :mod:`.support`: an empty ROS domain, the out folder, stopping processes.
* :mod:`.shared_process`: nodes that share a process: its name, its parameter file, its log
  split by node, the node a crash is blamed on.

After a run, for plots, a :class:`RunResult` holds ``poses`` (:class:`Pose`), ``currents``
(:class:`CurrentSample`), ``estimates`` (:class:`EstimateSample`) and ``decisions``
(:class:`DecisionSample`),
``selector_switches`` (:class:`SelectorSwitch`), ``mode_switches`` (:class:`ModeSwitch`),
``mode_timeline`` ((t_s, mode) pairs) and ``baselines`` (mode -> :class:`RunResult`).
"""

from exoter_bringup.orchestration.observer import (
    CurrentSample,
    DecisionSample,
    EstimateSample,
    Pose,
    SelectorSwitch,
)
from exoter_bringup.orchestration.runner import run_scenario
from exoter_bringup.orchestration.scenario import (
    Event,
    Scenario,
    ScenarioError,
    StopWhen,
    baseline_scenario,
    load_scenario,
    parse_scenario,
)
from exoter_bringup.orchestration.summary import ModeSwitch, RunResult
from exoter_bringup.orchestration.support import OrchestrationError

__all__ = [
    "CurrentSample",
    "DecisionSample",
    "EstimateSample",
    "Event",
    "ModeSwitch",
    "OrchestrationError",
    "Pose",
    "RunResult",
    "Scenario",
    "ScenarioError",
    "SelectorSwitch",
    "StopWhen",
    "baseline_scenario",
    "load_scenario",
    "parse_scenario",
    "run_scenario",
]
