"""Scenario files (``config/scenarios/*.yaml``): loading and validation.

Schema (every scenario file repeats it in its header comment)::

    name: nd_then_ww          # optional, default the file name; letters, digits, . _ -
    description: text         # optional
    duration_s: 16.0          # simulated seconds the run lasts at most, > 0 (required)
    record: true              # record every topic into DIR/bag (default true)
    nodes:                    # required; node name -> parameter overrides (or nothing)
      exoter_sim_node: {terrain: 4}     # required: the simulation is the clock
      exoter_planner: {}
    events:                   # optional, sent when the simulation time reaches at_s
      - {at_s: 8.0, mode: wheel_walking}   # /locomotion_mode (latched)
      - {at_s: 4.0, speed_mps: 0.05}       # /cmd_vel linear.x
    stop_when:                # optional: end the run before duration_s
      course_end: true        # when the true base_link (/ground_truth/odom) reaches the
                              # end of the sim's course along its centreline (needs
                              # nodes.exoter_sim_node.course); default false
      no_progress_s: 10.0     # "stuck": the rover moved less than STUCK_SPEED_MPS * S over
                              # the last S simulated seconds (checked from S s on);
                              # 0 < S < duration_s
    baselines: [normal_driving, wheel_walking]   # optional, needs exoter_mode_selector:
                              # after the run, the same scenario once per mode without the
                              # selector (exoter_planner's initial_mode = that mode), in
                              # DIR/baseline_<mode>/
    processes:                # optional: nodes that share one process (exoter_node_container),
      - [exoter_sim_node, exoter_planner]   # each list one process of 2 or more of the nodes;
                              # the others run one per process. Default: DEFAULT_PROCESSES
                              # of the registry (those of its groups in the scenario); [] =
                              # every node in a process of its own. The sim shares one only
                              # in lockstep; the recorder and the Foxglove bridge never do

The parameters a node takes are those of its file ``config/<node>.yaml``; a value must have
the type of the value there (an integer is fine for a float). With ``exoter_mode_selector``
in the nodes the selector commands /locomotion_mode: ``mode`` events are refused, and
``exoter_planner`` and ``exoter_slip_estimator`` are required; the selector's settings, its
BLM table and the planner's step factor (it needs a correction line) are checked here, as
the node would at start-up. With ``exoter_path_follower`` the follower commands /cmd_vel:
``speed_mps`` events are refused, ``exoter_planner`` is required, and its ``course`` is the
sim's unless it names one (checked here). A course of the sim or the follower, the sim's
``sensor_faults_file``, the selector's ``table_file`` or ``switch_costs_file`` given as a
file path relative to the current folder is made absolute, once, before the checks (the
nodes run in the repository folder); a course, the sim's ``sensor_profile`` (a
profile of config/sensors.yaml; '' = its default) and its sensor faults are checked when the
scenario is loaded. Every mistake is a :class:`ScenarioError` whose one-line message names
the file and the key.
"""

from __future__ import annotations

import difflib
import math
import re
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, NoReturn

import yaml

from exoter_bringup.orchestration.registry import (
    DEFAULT_PROCESSES,
    MODE_SELECTOR_NODE,
    NODES,
    PATH_FOLLOWER_NODE,
    PLANNER_NODE,
    SIM_NODE,
    SLIP_ESTIMATOR_NODE,
    known_parameters,
)
from exoter_bringup.processes import ParamValue
from exoter_core.config import ConfigError, default_config_dir, load_project_config
from exoter_core.onboard.estimation.slip_correction import CORRECTION_FILE, SlipCorrection
from exoter_core.onboard.planning.gait import MODES, STOP
from exoter_core.onboard.selection.blm_table import blm_table_path, load_blm_table
from exoter_core.onboard.selection.mode_selection import (
    EXPECTED_SAVING,
    SelectorSettings,
    SelectorSettingsError,
)
from exoter_core.onboard.selection.switch_costs import load_switch_costs, switch_costs_path
from exoter_core.world.course import Course, load_course

TOP_KEYS = ("name", "description", "duration_s", "record", "nodes", "events", "stop_when",
            "baselines", "processes")
EVENT_KINDS = ("mode", "speed_mps")  # exactly one per event, besides at_s
STOP_WHEN_KEYS = ("course_end", "no_progress_s")
BASELINE_MODES = tuple(m for m in MODES if m != STOP)
_NAME_RE = re.compile(r"^[A-Za-z0-9_.-]+$")


class ScenarioError(ConfigError):
    """A mistake in a scenario (file and key in the message)."""


@dataclass(frozen=True)
class Event:
    """Something sent to the graph when the simulation time reaches ``at_s``."""

    at_s: float
    kind: str  # one of EVENT_KINDS
    value: str | float

    def describe(self) -> str:
        if self.kind == "mode":
            return f"/locomotion_mode {self.value}"
        return f"/cmd_vel linear.x {self.value} m/s"

    def as_json(self) -> dict[str, Any]:
        return {"at_s": self.at_s, self.kind: self.value}


@dataclass(frozen=True)
class StopWhen:
    """Conditions that end a run before ``duration_s``."""

    course_end: bool = False  # the true base_link x (/ground_truth/odom) reached course_end_x
    course_end_x: float | None = None  # end of the sim's course (m), set with course_end
    no_progress_s: float | None = None  # window of the "stuck" check (simulated s)

    @property
    def any(self) -> bool:
        return self.course_end or self.no_progress_s is not None

    def as_json(self) -> dict[str, Any]:
        return {"course_end": self.course_end, "course_end_x_m": self.course_end_x,
                "no_progress_s": self.no_progress_s}


@dataclass(frozen=True)
class Scenario:
    """A validated scenario: what to start, for how long, and what to send when."""

    name: str
    duration_s: float
    nodes: dict[str, dict[str, ParamValue]]  # registry order; overrides as given
    record: bool = True
    events: tuple[Event, ...] = ()  # sorted by at_s (stable)
    description: str = ""
    source: str = "<scenario>"  # the file it came from
    config_dir: Path = field(default_factory=default_config_dir)
    stop_when: StopWhen = field(default_factory=StopWhen)
    baselines: tuple[str, ...] = ()  # modes to run without the selector after the run
    # the sim's course (None: none): progress along it, the course end, the cross-track error
    course: Course | None = field(default=None, compare=False)
    baseline_of: str | None = None  # the mode, when this is a baseline of another scenario
    # the nodes that share a process, each group in registry order (the others: one each)
    processes: tuple[tuple[str, ...], ...] = ()

    @property
    def has_selector(self) -> bool:
        return MODE_SELECTOR_NODE in self.nodes


def baseline_scenario(scenario: Scenario, mode: str) -> Scenario:
    """``scenario`` in one fixed mode: without the selector (nor the planner's wait for its
    answers), exoter_planner's initial_mode ``mode``, no baselines of its own (the stop
    conditions and the other events stay)."""
    if mode not in BASELINE_MODES:
        raise ScenarioError(f"{scenario.source}: baselines: {mode!r} is not one of "
                            f"{list(BASELINE_MODES)}")
    nodes = {name: dict(params) for name, params in scenario.nodes.items()
             if name != MODE_SELECTOR_NODE}
    nodes.setdefault(PLANNER_NODE, {})["initial_mode"] = mode
    nodes[PLANNER_NODE].pop("wait_for_mode_command", None)  # no selector to answer
    nodes = {name: nodes[name] for name in NODES if name in nodes}  # registry order
    events = tuple(e for e in scenario.events if e.kind != "mode")
    processes = tuple(kept for group in scenario.processes
                      if len(kept := tuple(n for n in group if n in nodes)) > 1)
    return replace(scenario, name=f"{scenario.name}-baseline_{mode}", nodes=nodes,
                   events=events, baselines=(), baseline_of=mode, processes=processes,
                   description=f"baseline {mode} of {scenario.name}"
                   + (f": {scenario.description}" if scenario.description else ""))


def load_scenario(path: str | Path, config_dir: str | Path | None = None) -> Scenario:
    """Read and validate a scenario file; :class:`ScenarioError` on any mistake."""
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as exc:
        raise ScenarioError(f"{path}: cannot read the scenario: {exc.strerror}") from None
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f"line {mark.line + 1}: " if mark is not None else ""
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise ScenarioError(f"{path}: {where}not valid YAML ({problem})") from None
    return parse_scenario(data, str(path), default_name=path.stem, config_dir=config_dir)


def parse_scenario(data: Any, source: str = "<scenario>", default_name: str = "scenario",
                   config_dir: str | Path | None = None) -> Scenario:
    """Validate a scenario given as plain data (what a YAML file loads to)."""
    cdir = Path(config_dir) if config_dir else default_config_dir()
    v = _Validator(source)
    if not isinstance(data, dict):
        v.fail("top level", f"must be a mapping with keys {list(TOP_KEYS)}, "
               f"got {_type_name(data)}")
    v.check_keys(data, TOP_KEYS, "top level")
    name = v.string(data.get("name", default_name), "name")
    if not _NAME_RE.match(name):
        v.fail("name", f"{name!r} may hold only letters, digits, '.', '_' and '-'")
    description = v.string(data.get("description", ""), "description")
    if "duration_s" not in data:
        v.fail("duration_s", "missing (simulated seconds the run lasts)")
    duration = v.number(data["duration_s"], "duration_s")
    if duration <= 0.0:
        v.fail("duration_s", f"must be > 0, got {duration}")
    record = v.boolean(data.get("record", True), "record")
    nodes, files = _parse_nodes(v, data.get("nodes"), cdir)
    nodes = _with_absolute_paths(nodes, files)  # the checks below only read
    _check_selector(v, nodes, files, cdir)
    events = _parse_events(v, data.get("events"), duration, cdir,
                           selector=MODE_SELECTOR_NODE in nodes)
    course = _check_course(v, nodes, cdir)
    course_end_x = course.end_x if course is not None else None
    _check_follower(v, nodes, files, events, cdir)
    _check_speed_events(v, nodes, files, events)
    _check_sensors(v, nodes, files, cdir)
    _check_drive_model(v, nodes, files)
    stop_when = _parse_stop_when(v, data.get("stop_when"), duration, course_end_x)
    baselines = _parse_baselines(v, data.get("baselines"), nodes)
    processes = _parse_processes(v, data.get("processes", _NOT_GIVEN), nodes)
    return Scenario(name=name, duration_s=duration, nodes=nodes, record=record,
                    events=events, description=description, source=source, config_dir=cdir,
                    stop_when=stop_when, baselines=baselines, course=course,
                    processes=processes)


_NOT_GIVEN = object()  # a key the scenario does not have (None is a key given empty)


def _parse_processes(v: _Validator, raw: Any, nodes: dict[str, dict[str, ParamValue]]
                     ) -> tuple[tuple[str, ...], ...]:
    """The groups of nodes that share a process, each in registry order; no key: the
    registry's DEFAULT_PROCESSES restricted to the scenario's nodes (an empty key is an error:
    ``[]`` says one process per node)."""
    if raw is _NOT_GIVEN:
        groups = [[n for n in NODES if n in group and n in nodes] for group in DEFAULT_PROCESSES]
        if not _sim_lockstep(nodes):
            groups = [g for g in groups if SIM_NODE not in g]
        return tuple(tuple(g) for g in groups if len(g) > 1)
    if not isinstance(raw, list) or not all(isinstance(g, list) for g in raw):
        v.fail("processes", "must be a list of lists of node names, like "
               f"[[{SIM_NODE}, {PLANNER_NODE}]] ([] = one process per node), got "
               f"{_type_name(raw)}")
    seen: set[str] = set()
    out = []
    for i, group in enumerate(raw):
        key = f"processes[{i}]"
        if len(group) < 2:
            v.fail(key, f"a shared process needs 2 or more nodes, got {group}")
        for name in group:
            if not isinstance(name, str) or name not in nodes:
                v.fail(key, f"{name!r} is not one of the scenario's nodes "
                       f"({', '.join(nodes)}){_did_you_mean(str(name), nodes)}")
            if NODES[name].module is None:
                v.fail(key, f"{name} cannot share a process: it needs the single-threaded "
                       "executor")
            if name in seen:
                v.fail(key, f"{name} is in more than one process")
            seen.add(name)
        if SIM_NODE in group and not _sim_lockstep(nodes):
            v.fail(key, f"{SIM_NODE} shares a process only in lockstep (its free-running "
                   "loop would starve the others): drop it from the group or set its "
                   "lockstep: true")
        out.append(tuple(n for n in NODES if n in group))
    return tuple(out)


def _sim_lockstep(nodes: dict[str, dict[str, ParamValue]]) -> bool:
    """Whether the scenario's sim runs in lockstep (the runner's default)."""
    return bool(nodes.get(SIM_NODE, {}).get("lockstep", NODES[SIM_NODE].defaults["lockstep"]))


def _parse_nodes(v: _Validator, raw: Any, cdir: Path
                 ) -> tuple[dict[str, dict[str, ParamValue]], dict[str, dict[str, ParamValue]]]:
    """The scenario's overrides per node, checked against the node's parameter file, and
    the values of those files (``known_parameters``) per node."""
    if raw is None:
        v.fail("nodes", f"missing: a mapping of node name to parameters, with {SIM_NODE}")
    if not isinstance(raw, dict):
        v.fail("nodes", f"must be a mapping of node name to parameters, got {_type_name(raw)}")
    for name in raw:
        if name not in NODES:
            v.fail(f"nodes.{name}", f"unknown node{_did_you_mean(name, NODES)}; "
                   f"known: {list(NODES)}")
    if SIM_NODE not in raw:
        v.fail("nodes", f"{SIM_NODE} is required (the simulation is the clock of the run)")
    nodes: dict[str, dict[str, ParamValue]] = {}
    files: dict[str, dict[str, ParamValue]] = {}
    for name, spec in NODES.items():  # registry order
        if name not in raw:
            continue
        overrides = raw[name] if raw[name] is not None else {}
        if not isinstance(overrides, dict):
            v.fail(f"nodes.{name}", "must be a mapping of parameter to value (or nothing), "
                   f"got {_type_name(overrides)}")
        try:
            known = files[name] = known_parameters(spec, cdir)
        except ConfigError as exc:
            v.fail(f"nodes.{name}", str(exc))
        checked: dict[str, ParamValue] = {}
        for pname, value in overrides.items():
            key = f"nodes.{name}.{pname}"
            if pname not in known:
                v.fail(key, f"unknown parameter of {name}{_did_you_mean(str(pname), known)}; "
                       f"known: {sorted(known)}")
            checked[pname] = v.like(value, known[pname], key)
        nodes[name] = checked
    lockstep = nodes[SIM_NODE].get("lockstep", NODES[SIM_NODE].defaults["lockstep"])
    if lockstep and PLANNER_NODE not in nodes:
        v.fail("nodes", f"{SIM_NODE} runs in lockstep (the default) and waits for "
               f"/joint_commands: add {PLANNER_NODE} or set lockstep: false")
    return nodes, files


def _parse_events(v: _Validator, raw: Any, duration: float, cdir: Path,
                  selector: bool = False) -> tuple[Event, ...]:
    if raw is None:
        return ()
    if not isinstance(raw, list):
        v.fail("events", f"must be a list of {{at_s: ..., mode: ...}} or "
               f"{{at_s: ..., speed_mps: ...}}, got {_type_name(raw)}")
    events = []
    speed_limit: float | None = None  # from config/locomotion.yaml, read at the first need
    for i, item in enumerate(raw):
        key = f"events[{i}]"
        if not isinstance(item, dict):
            v.fail(key, f"must be a mapping like {{at_s: 8.0, mode: wheel_walking}}, "
                   f"got {_type_name(item)}")
        v.check_keys(item, ("at_s", *EVENT_KINDS), key)
        if "at_s" not in item:
            v.fail(f"{key}.at_s", "missing (simulated time of the event, s)")
        at_s = v.number(item["at_s"], f"{key}.at_s")
        if at_s < 0.0:
            v.fail(f"{key}.at_s", f"must be >= 0, got {at_s}")
        if at_s >= duration:
            v.fail(f"{key}.at_s", f"{at_s} s is not before the end of the run "
                   f"(duration_s {duration})")
        kinds = [k for k in EVENT_KINDS if k in item]
        if len(kinds) != 1:
            v.fail(key, f"needs exactly one of {list(EVENT_KINDS)}, got {kinds or 'none'}")
        kind = kinds[0]
        if kind == "mode":
            if selector:
                v.fail(f"{key}.mode", f"{MODE_SELECTOR_NODE} commands /locomotion_mode in this "
                       "scenario: a mode event would be a second commander; remove the event "
                       "(the start mode is the initial_mode of the selector and the planner) "
                       "or the selector")
            mode = v.string(item["mode"], f"{key}.mode")
            if mode not in MODES:
                v.fail(f"{key}.mode", f"unknown locomotion mode {mode!r}; known: {list(MODES)}")
            events.append(Event(at_s, kind, mode))
        else:
            speed = v.number(item["speed_mps"], f"{key}.speed_mps")
            if speed_limit is None:
                speed_limit = load_project_config(cdir).locomotion.planner.max_body_speed
            if not 0.0 <= speed <= speed_limit:
                v.fail(f"{key}.speed_mps", f"{speed} m/s is outside [0, {speed_limit}] "
                       "(planner.max_body_speed_mps in config/locomotion.yaml)")
            events.append(Event(at_s, kind, speed))
    return tuple(sorted(events, key=lambda e: e.at_s))


def _check_selector(v: _Validator, nodes: dict[str, dict[str, ParamValue]],
                    files: dict[str, dict[str, ParamValue]], cdir: Path) -> None:
    if MODE_SELECTOR_NODE not in nodes:
        return
    missing = [n for n in (PLANNER_NODE, SLIP_ESTIMATOR_NODE) if n not in nodes]
    if missing:
        v.fail("nodes", f"{MODE_SELECTOR_NODE} needs {PLANNER_NODE} (which it commands) and "
               f"{SLIP_ESTIMATOR_NODE} (whose estimates it takes): add {' and '.join(missing)}")
    # the effective parameters: the node's file, the scenario's overrides on top
    selector, planner, estimator = ({**files[n], **nodes[n]} for n in (
        MODE_SELECTOR_NODE, PLANNER_NODE, SLIP_ESTIMATOR_NODE))
    # the selector commands its initial mode (latched) at start: the planner must start in it
    if selector.get("initial_mode") != planner.get("initial_mode"):
        v.fail(f"nodes.{MODE_SELECTOR_NODE}.initial_mode",
               f"{selector.get('initial_mode')!r} differs from the {PLANNER_NODE} initial_mode "
               f"{planner.get('initial_mode')!r}: the selector would switch the planner at the "
               "start; set both the same")
    # what the selector node checks at start-up, checked before anything starts
    try:
        SelectorSettings.from_parameters(selector)
    except SelectorSettingsError as exc:
        v.fail(f"nodes.{MODE_SELECTOR_NODE}", str(exc))
    table_file = str(selector.get("table_file") or "")
    try:
        load_blm_table(blm_table_path(table_file, str(selector.get("config_dir") or cdir)))
    except ConfigError as exc:
        v.fail(f"nodes.{MODE_SELECTOR_NODE}.table_file", f"no usable BLM table: {_one_line(exc)}")
    if selector.get("rule") == EXPECTED_SAVING:  # the measured switch costs it weighs
        costs_file = str(selector.get("switch_costs_file") or "")
        try:
            load_switch_costs(switch_costs_path(costs_file,
                                                str(selector.get("config_dir") or cdir)))
        except ConfigError as exc:
            v.fail(f"nodes.{MODE_SELECTOR_NODE}.switch_costs_file",
                   f"no usable switch costs: {_one_line(exc)}")
    # in wheel walking the selector decides on the corrected accelerated-step estimates
    factor = planner.get("accelerated_step_factor")
    if estimator.get("use_correction", True) and isinstance(factor, int | float):
        path = Path(str(estimator.get("config_dir") or cdir)) / CORRECTION_FILE
        try:
            correction = SlipCorrection.load(path)
        except ConfigError as exc:
            v.fail(f"nodes.{SLIP_ESTIMATOR_NODE}", _one_line(exc))
        why = correction.no_line_for(factor)
        if why:
            v.fail(f"nodes.{PLANNER_NODE}.accelerated_step_factor",
                   f"{why} in {path.parent}: every step estimate would be invalid and "
                   f"{MODE_SELECTOR_NODE} blind in wheel walking")


def _one_line(exc: Exception) -> str:
    """An error's text on one line (a YAML error spans several)."""
    return " ".join(line.strip() for line in str(exc).splitlines()
                    if line.strip() and line.strip() != "^")


def _with_absolute_paths(nodes: Mapping[str, Mapping[str, ParamValue]],
                         files: Mapping[str, Mapping[str, ParamValue]]
                         ) -> dict[str, dict[str, ParamValue]]:
    """``nodes`` (a new mapping) with every file its nodes will read made absolute, since the
    nodes run in another folder: the sim's and the follower's course when it is a file (else
    a name in config/courses; the scenario's course only, as the nodes' parameter files name
    none), the selector's BLM table and, with the expected-saving rule, its switch costs,
    the sim's fault file; the path follower follows the sim's course unless it names its
    own. The checks then read the result and change nothing, in any order."""
    out = {name: dict(params) for name, params in nodes.items()}

    def absolute(name: str, key: str, course: bool = False) -> None:
        if name not in out:
            return
        given = out[name] if course else {**files.get(name, {}), **out[name]}
        value = str(given.get(key) or "")
        if not value:
            return
        path = Path(value)
        if course and not (path.suffix or path.is_file()):
            return  # a name in config/courses
        out[name][key] = str(path.expanduser().resolve())

    absolute(SIM_NODE, "course", course=True)
    follower = out.get(PATH_FOLLOWER_NODE)
    if follower is not None and not follower.get("course") and out[SIM_NODE].get("course"):
        follower["course"] = out[SIM_NODE]["course"]
    absolute(PATH_FOLLOWER_NODE, "course", course=True)
    absolute(MODE_SELECTOR_NODE, "table_file")
    selector = {**files.get(MODE_SELECTOR_NODE, {}), **out.get(MODE_SELECTOR_NODE, {})}
    if selector.get("rule") == EXPECTED_SAVING:  # the measured switch costs it weighs
        absolute(MODE_SELECTOR_NODE, "switch_costs_file")
    absolute(SIM_NODE, "sensor_faults_file")
    if follower is not None and PLANNER_NODE in out:
        # the follower commands every tick (on its onboard pose or its copy of the filter):
        # the planner's answer waits for it (lockstep)
        out[PLANNER_NODE].setdefault("wait_for_cmd_vel", True)
    if all(name in out for name in (MODE_SELECTOR_NODE, SLIP_ESTIMATOR_NODE, PLANNER_NODE)):
        # the selector answers every tick the estimator took, and the planner's next answer
        # waits for it (lockstep: a run with the selector repeats exactly)
        out[MODE_SELECTOR_NODE].setdefault("lockstep", True)
        out[PLANNER_NODE].setdefault("wait_for_mode_command",
                                     bool(out[MODE_SELECTOR_NODE]["lockstep"]))
    return out


def _check_course(v: _Validator, nodes: dict[str, dict[str, ParamValue]],
                  cdir: Path) -> Course | None:
    """The sim's course (None without one), checked with load_course."""
    sim = nodes[SIM_NODE]
    course = sim.get("course", "")
    if not course:
        return None
    assert isinstance(course, str)  # checked against the parameter file
    config_dir = sim.get("config_dir") or cdir
    try:
        return load_course(course, load_project_config(str(config_dir)))
    except ConfigError as exc:
        v.fail(f"nodes.{SIM_NODE}.course", f"not a valid course: {_one_line(exc)}")


def _check_follower(v: _Validator, nodes: dict[str, dict[str, ParamValue]],
                    files: dict[str, dict[str, ParamValue]], events: tuple[Event, ...],
                    cdir: Path) -> None:
    """The path follower's course (the sim's unless it names one), its planner, and no second
    commander of /cmd_vel."""
    follower = nodes.get(PATH_FOLLOWER_NODE)
    if follower is None:
        return
    if PLANNER_NODE not in nodes:
        v.fail("nodes", f"{PATH_FOLLOWER_NODE} commands {PLANNER_NODE} (/cmd_vel): add it")
    speeds = [e for e in events if e.kind == "speed_mps"]
    if speeds:
        v.fail("events", f"{PATH_FOLLOWER_NODE} commands /cmd_vel in this scenario: a speed "
               f"event would be a second commander; set nodes.{PATH_FOLLOWER_NODE}.speed_mps")
    course = str(follower.get("course") or "")
    if not course:
        v.fail(f"nodes.{PATH_FOLLOWER_NODE}.course", "the course to follow is missing: set it, "
               f"or set nodes.{SIM_NODE}.course (the follower then follows the sim's course)")
    config_dir = follower.get("config_dir") or cdir
    try:
        load_course(course, load_project_config(str(config_dir)))
    except ConfigError as exc:
        v.fail(f"nodes.{PATH_FOLLOWER_NODE}.course", f"not a valid course: {_one_line(exc)}")


def _check_speed_events(v: _Validator, nodes: dict[str, dict[str, ParamValue]],
                        files: dict[str, dict[str, ParamValue]],
                        events: tuple[Event, ...]) -> None:
    """A speed event goes out as a geometry_msgs/TwistStamped /cmd_vel (applied at its tick):
    a planner that takes plain Twist would never match it."""
    if PLANNER_NODE not in nodes or not any(e.kind == "speed_mps" for e in events):
        return
    if not {**files[PLANNER_NODE], **nodes[PLANNER_NODE]}.get("enable_stamped_cmd_vel", True):
        v.fail("events", "a speed event is a stamped /cmd_vel (geometry_msgs/TwistStamped), and "
               f"{PLANNER_NODE} takes plain Twist: set nodes.{PLANNER_NODE}."
               "enable_stamped_cmd_vel: true, or drop the speed events")


def _check_drive_model(v: _Validator, nodes: dict[str, dict[str, ParamValue]],
                       files: dict[str, dict[str, ParamValue]]) -> None:
    """The sim's drive model, checked as the sim node checks it."""
    from exoter_core.config import DRIVE_MODELS

    model = {**files[SIM_NODE], **nodes[SIM_NODE]}.get("drive_model") or ""
    if model not in ("", *DRIVE_MODELS):
        v.fail(f"nodes.{SIM_NODE}.drive_model",
               f"unknown drive model {model!r}; known: {list(DRIVE_MODELS)} ('' = the config's)")


def _check_sensors(v: _Validator, nodes: dict[str, dict[str, ParamValue]],
                   files: dict[str, dict[str, ParamValue]], cdir: Path) -> None:
    """The sim's sensor profile and fault file, checked as the sim node loads them."""
    from exoter_core.sensors.faults import load_sensor_faults
    from exoter_core.sensors.profile import load_sensor_profile

    sim = {**files[SIM_NODE], **nodes[SIM_NODE]}
    config_dir = str(sim.get("config_dir") or cdir)
    profile = str(sim.get("sensor_profile") or "")
    try:
        load_sensor_profile(config_dir, profile)
    except ConfigError as exc:
        v.fail(f"nodes.{SIM_NODE}.sensor_profile", _one_line(exc))
    faults = str(sim.get("sensor_faults_file") or "")
    if not faults:
        return
    try:
        load_sensor_faults(Path(faults))
    except (ConfigError, OSError) as exc:
        v.fail(f"nodes.{SIM_NODE}.sensor_faults_file", _one_line(exc))


def _parse_stop_when(v: _Validator, raw: Any, duration: float,
                     course_end_x: float | None) -> StopWhen:
    if raw is None:
        return StopWhen()
    if not isinstance(raw, dict):
        v.fail("stop_when", "must be a mapping like {course_end: true, no_progress_s: 10.0}, "
               f"got {_type_name(raw)}")
    v.check_keys(raw, STOP_WHEN_KEYS, "stop_when")
    course_end = v.boolean(raw.get("course_end", False), "stop_when.course_end")
    if course_end and course_end_x is None:
        v.fail("stop_when.course_end", f"needs a course: set nodes.{SIM_NODE}.course (a "
               "course file, or a name in config/courses)")
    no_progress = None
    if raw.get("no_progress_s") is not None:
        no_progress = v.number(raw["no_progress_s"], "stop_when.no_progress_s")
        if no_progress <= 0.0:
            v.fail("stop_when.no_progress_s", f"must be > 0, got {no_progress}")
        if no_progress >= duration:
            v.fail("stop_when.no_progress_s", f"{no_progress} s is not shorter than the run "
                   f"(duration_s {duration}): it would never be checked")
    return StopWhen(course_end=course_end, course_end_x=course_end_x if course_end else None,
                    no_progress_s=no_progress)


def _parse_baselines(v: _Validator, raw: Any,
                     nodes: dict[str, dict[str, ParamValue]]) -> tuple[str, ...]:
    if raw is None:
        return ()
    if not isinstance(raw, list):
        v.fail("baselines", f"must be a list of modes like {list(BASELINE_MODES)}, "
               f"got {_type_name(raw)}")
    if raw and MODE_SELECTOR_NODE not in nodes:
        v.fail("baselines", f"need {MODE_SELECTOR_NODE} in the nodes (a baseline is the "
               "scenario without the selector, in one fixed mode)")
    modes: list[str] = []
    for i, item in enumerate(raw):
        key = f"baselines[{i}]"
        mode = v.string(item, key)
        if mode == STOP:
            v.fail(key, f"{STOP!r} is no baseline (the rover would not move); "
                   f"choose from {list(BASELINE_MODES)}")
        if mode not in BASELINE_MODES:
            v.fail(key, f"unknown locomotion mode {mode!r}{_did_you_mean(mode, BASELINE_MODES)};"
                   f" choose from {list(BASELINE_MODES)}")
        if mode in modes:
            v.fail(key, f"{mode!r} is listed twice")
        modes.append(mode)
    return tuple(modes)


class _Validator:
    """Type checks that raise ScenarioError naming ``source`` and the key."""

    def __init__(self, source: str) -> None:
        self.source = source

    def fail(self, key: str, problem: str) -> NoReturn:
        raise ScenarioError(f"{self.source}: {key}: {problem}")

    def check_keys(self, data: Mapping[Any, Any], allowed: tuple[str, ...], where: str) -> None:
        for key in data:
            if key not in allowed:
                prefix = "" if where == "top level" else f"{where}."
                self.fail(f"{prefix}{key}", f"unknown key{_did_you_mean(str(key), allowed)}; "
                          f"allowed: {list(allowed)}")

    def number(self, value: Any, key: str) -> float:
        if isinstance(value, bool) or not isinstance(value, int | float):
            self.fail(key, f"must be a number, got {_type_name(value)} {value!r}")
        if not math.isfinite(value):
            self.fail(key, f"must be finite, got {value}")
        return float(value)

    def string(self, value: Any, key: str) -> str:
        if not isinstance(value, str):
            self.fail(key, f"must be a string, got {_type_name(value)} {value!r}")
        return value

    def boolean(self, value: Any, key: str) -> bool:
        if not isinstance(value, bool):
            self.fail(key, f"must be true or false, got {_type_name(value)} {value!r}")
        return value

    def like(self, value: Any, reference: Any, key: str) -> ParamValue:
        """``value`` checked against the type of ``reference`` (a parameter file's value)."""
        if isinstance(reference, bool):
            return self.boolean(value, key)
        if isinstance(reference, int):
            if isinstance(value, bool) or not isinstance(value, int):
                self.fail(key, f"must be an integer, got {_type_name(value)} {value!r}")
            return value
        if isinstance(reference, float):
            return self.number(value, key)
        if isinstance(reference, str):
            return self.string(value, key)
        if isinstance(reference, list):
            if not isinstance(value, list):
                self.fail(key, f"must be a list, got {_type_name(value)} {value!r}")
            item_ref = reference[0] if reference else None
            return [self.like(x, item_ref, f"{key}[{i}]") for i, x in enumerate(value)]
        if not isinstance(value, bool | int | float | str):
            self.fail(key, f"must be a boolean, number or string, got {_type_name(value)}")
        return value


def _type_name(value: Any) -> str:
    return {bool: "a boolean", int: "an integer", float: "a number", str: "a string",
            list: "a list", dict: "a mapping", type(None): "nothing"}.get(
                type(value), type(value).__name__)


def _did_you_mean(word: str, options: Any) -> str:
    close = difflib.get_close_matches(word, [str(o) for o in options], n=1)
    return f" (did you mean {close[0]!r}?)" if close else ""
