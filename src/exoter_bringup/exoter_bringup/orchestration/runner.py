"""Running a scenario: the node graph over DDS, a process per node or several nodes in one
(the scenario's ``processes``: an exoter_node_container), then a summary.

Start: every process at once (the recorder first): the sim starts paused (``start_paused``)
and publishes nothing of the run until it is unpaused. Once all are up (their nodes and
topics on the graph), the recorder and the nodes that must hear the run from its first
message say they are matched (their ``matched TOPIC`` log lines), this process hears
/ground_truth/odom and the planner's active mode, and the events at 0 s are sent (for the
drivers they are also start-up parameters), the runner calls the sim's ~/unpause until the
state at t = 0 reaches it; the sim itself waits until its publishers have matched every
subscription on the graph (DDS discovery is not symmetric). So every node has the run from
t = 0. The run lasts ``duration_s`` of simulated time (the /ground_truth/odom stamps), or
less when a ``stop_when`` condition holds on a true pose first (the run then ends at that
pose's stamp: the figures stop there); the other events are sent when this process sees the
simulation time reach them. A scenario with ``baselines`` is then run once per baseline
mode, without the selector, into ``OUT/baseline_<mode>/``, one after the other, each on its
own domain like the main run. Stop: the drivers first, the listeners next (reverse start
order), the sim, the recorder last, a process at the turn of the first of its nodes (the
sim's with the drivers it shares: registry.stop_order): the lockstep loop stops first, and the
bag gets every message; a process once, with its registry ``stop_signal`` (SIGTERM for the nodes,
SIGINT for the recorder, which finalizes the bag on it), then SIGINT, SIGTERM, SIGKILL. If a
process dies the rest are stopped the same way and the run reports the node (in a shared
process the one its log names: ``[node] error: ...``; else the process's nodes), its exit
code and its last log lines.
"""

from __future__ import annotations

import contextlib
import time
from collections import deque
from collections.abc import Callable
from pathlib import Path

from exoter_bringup.orchestration.observer import Observer, Pose
from exoter_bringup.orchestration.registry import (
    NODES,
    PLANNER_NODE,
    RECORDER,
    SIM_NODE,
    NodeSpec,
    known_parameters,
    match_targets,
    parameter_file,
    stop_order,
)
from exoter_bringup.orchestration.scenario import (
    Event,
    Scenario,
    StopWhen,
    baseline_scenario,
    load_scenario,
)
from exoter_bringup.orchestration.shared_process import (
    CONTAINER_EXECUTABLE,
    CONTAINER_PACKAGE,
    blamed_node,
    node_lines,
    process_label,
    split_process_log,
    write_parameter_file,
)
from exoter_bringup.orchestration.summary import (
    NodeRecord,
    RunResult,
    SentEvent,
    annotate_switches,
    describe_exit,
    mode_switches,
    steady_real_time_factor,
)
from exoter_bringup.orchestration.support import (
    OrchestrationError,
    join_empty_domain,
    log_tail,
    prepare_out_dir,
    sigint_ignored,
    stop_process,
)
from exoter_bringup.processes import NodeProcess, ParamValue, executable_path, start_ros2_run
from exoter_bringup.recorder_process import matched_counts, matched_topics
from exoter_core.onboard.selection.progress import ProgressWindow
from exoter_core.protocols import STUCK_SPEED_MPS
from exoter_core.tick_timing import PhaseTimer
from exoter_core.world.course import Course
from exoter_ros_common import topics

UP_TIMEOUT_S = 60.0  # wall seconds for a node to appear on the graph
STALL_TIMEOUT_S = 30.0  # wall seconds without new simulation time: the graph is stuck
LISTENER_TIMEOUT_S = 10.0  # wall seconds for the planner to match the event publishers
DRAIN_S = 0.2  # wall seconds to take in what is still in flight at the end
RECORDER_MATCH_TIMEOUT_S = 15.0  # wall seconds for the recorder to match a node's topics
DISCOVERY_SETTLE_S = 0.2  # wall seconds of idle graph after the checks, before the start
SIM_MATCH_TIMEOUT_S = 10.0  # wall s the sim's publishers get to match what this process sees
UNPAUSE_ANSWER_S = 1.0  # wall seconds an answer of the paused sim is waited for
UNPAUSE_RETRY_S = 0.25  # wall seconds after it before asking the paused sim again
INTRUDER_CHECK_S = 1.0  # wall seconds between checks for a second ground-truth publisher
TRUTH_ODOM = "/" + topics.GROUND_TRUTH_ODOM  # a scenario runs one rover, in the root namespace

Log = Callable[[str], None]


class RunFailure(Exception):
    """The run stopped early; ``node`` is the node to blame, if one is."""

    def __init__(self, message: str, node: str | None = None) -> None:
        super().__init__(message)
        self.node = node


def baseline_dir(mode: str) -> str:
    """The subfolder of a run's out folder that holds its baseline in ``mode``."""
    return f"baseline_{mode}"


def run_scenario(scenario: str | Path | Scenario, out_dir: str | Path,
                 domain_id: int | None = None, log: Log | None = None,
                 baselines: bool = True) -> RunResult:
    """Run ``scenario`` (a file or a :class:`Scenario`); results in ``out_dir``.

    ``out_dir`` gets ``bag/`` (if the scenario records), ``logs/<node>.log`` and
    ``summary.json``. A failed run returns a result with ``ok`` false (it raises only for
    mistakes found before anything starts: :class:`ScenarioError`, :class:`OrchestrationError`;
    and KeyboardInterrupt, after stopping everything and writing the summary).

    Then, if the run is ok and ``baselines`` is true, the scenario's baselines, each into
    ``out_dir/baseline_<mode>/`` (a run of its own, on its own domain unless ``domain_id``
    is given), in ``result.baselines``; the main ``summary.json`` is written again with
    their figures. A baseline that fails is recorded as such (``ok`` false), not raised.
    """
    if not isinstance(scenario, Scenario):
        scenario = load_scenario(scenario)
    log = log or (lambda _msg: None)
    out = Path(out_dir)
    result = _run_one(scenario, out, domain_id, log,
                      also_free=[out / baseline_dir(m) for m in scenario.baselines]
                      if baselines else [])
    if baselines and scenario.baselines:
        _run_baselines(result, domain_id, log)
    return result


def _run_baselines(result: RunResult, domain_id: int | None, log: Log) -> None:
    scenario = result.scenario
    try:
        if not result.ok:
            log(f"not running the baselines ({', '.join(scenario.baselines)}): the run failed")
            return
        for mode in scenario.baselines:
            base = baseline_scenario(scenario, mode)
            out = result.out_dir / baseline_dir(mode)
            log(f"baseline {mode}: {', '.join(base.nodes)}; out {out}")
            try:
                base_result = _run_one(base, out, domain_id,
                                       lambda msg, m=mode: log(f"[baseline {m}] {msg}"))
            except OrchestrationError as exc:  # e.g. no free domain: recorded, not raised
                base_result = RunResult(base, out, domain_id, error=str(exc))
                (out / "logs").mkdir(parents=True, exist_ok=True)
                base_result.write()
            result.baselines[mode] = base_result
            log(f"baseline {mode}: {_figures(base_result)}")
    finally:
        result.write()


def _figures(result: RunResult) -> str:
    if not result.ok:
        return f"failed: {result.error}"
    distance = "?" if result.distance_m is None else f"{result.distance_m:.3f} m"
    charge = "?" if result.charge_as is None else f"{result.charge_as:.2f} A s"
    per_m = "?" if result.as_per_m is None else f"{result.as_per_m:.2f} A s/m"
    return (f"ended by {result.ended_by} at {result.simulated_s:.2f} s, {distance}, "
            f"{charge}, {per_m}")


def _run_one(scenario: Scenario, out_dir: Path, domain_id: int | None, log: Log,
             also_free: list[Path] | None = None) -> RunResult:
    """One run of ``scenario`` into ``out_dir`` (``also_free``: folders that must not hold a
    run either, checked before anything starts)."""
    specs = [NODES[name] for name in scenario.nodes] + ([RECORDER] if scenario.record else [])
    for spec in specs:
        try:
            executable_path(spec.package, spec.executable)
        except FileNotFoundError:
            hint = ", or set 'record: false' in the scenario" if spec is RECORDER else ""
            raise OrchestrationError(
                f"{spec.name} is not installed (executable {spec.executable} of package "
                f"{spec.package}): run 'make setup'{hint}") from None
    if scenario.processes:
        try:
            executable_path(CONTAINER_PACKAGE, CONTAINER_EXECUTABLE)
        except FileNotFoundError:
            raise OrchestrationError(
                f"{CONTAINER_EXECUTABLE} of package {CONTAINER_PACKAGE} is not installed (the "
                "scenario's processes share it): run 'make setup', or set 'processes: []' in "
                "the scenario") from None
    out = prepare_out_dir(Path(out_dir), create=False)
    for folder in also_free or []:
        prepare_out_dir(folder, create=False)
    with contextlib.ExitStack() as stack:
        obs, domain_id = join_empty_domain(stack, domain_id)
        prepare_out_dir(out)
        run = _Run(scenario, out, domain_id, log)
        try:
            run.execute(obs)
        finally:
            run.result.write()
    return run.result


class StopCheck:
    """The ``stop_when`` conditions over the true poses (/ground_truth/odom), each looked at
    once.

    ``scan`` returns (ended_by, t_ns, what happened) for the first pose at or before
    ``end_ns`` that ends the run: base_link's path coordinate along the course's centreline
    (world x on a straight course) at or beyond the course's end (``course_end``), or, from
    ``no_progress_s`` on, a planar displacement over the last ``no_progress_s`` below
    STUCK_SPEED_MPS times that (``no_progress``); None until then.
    """

    def __init__(self, stop_when: StopWhen, course: Course | None = None) -> None:
        self.end_x = stop_when.course_end_x if stop_when.course_end else None
        self.course = course
        self.window_s = stop_when.no_progress_s
        self.progress = (None if self.window_s is None else
                         ProgressWindow(self.window_s, STUCK_SPEED_MPS))
        self._next = 0  # the next pose to look at

    @property
    def active(self) -> bool:
        return self.end_x is not None or self.progress is not None

    def scan(self, poses: list[Pose], end_ns: int) -> tuple[str, int, str] | None:
        while self._next < len(poses):
            pose = poses[self._next]
            if pose.t_ns > end_ns:
                return None
            x, y, _ = pose.position
            along = self.course.progress(x, y)[0] if self.course is not None else x
            if self.end_x is not None and along >= self.end_x:
                return ("course_end", pose.t_ns,
                        f"base_link at {along:.3f} m along the course reached its end "
                        f"({self.end_x:.3f} m)")
            self._next += 1
            if self.progress is not None:
                moved = self.progress.add(pose.t_ns * 1e-9, x, y)
                if self.progress.stalled(moved):
                    return ("no_progress", pose.t_ns,
                            f"no progress: moved {moved:.4f} m in the last {self.window_s} s "
                            f"(less than {self.progress.min_move:.4f} m)")
        return None


class _Run:
    def __init__(self, scenario: Scenario, out: Path, domain_id: int, log: Log) -> None:
        self.scenario, self.out, self.domain_id, self.log = scenario, out, domain_id, log
        self.result = RunResult(scenario, out, domain_id)
        self.procs: dict[str, NodeProcess] = {}  # in start order
        self.specs: dict[str, NodeSpec] = {}
        self.end_ns = int(round(scenario.duration_s * 1e9))
        specs = ([RECORDER] if scenario.record else []) + [NODES[n] for n in scenario.nodes]
        for spec in specs:  # every process of the run, "not started" until it is
            self.result.nodes[spec.name] = NodeRecord(
                spec.name, spec.package, spec.executable, out / "logs" / f"{spec.name}.log")
        self.run_start_wall: float | None = None  # when the held sim was released
        self.sim_end_wall: float | None = None

    def execute(self, obs: Observer) -> None:
        t0 = time.monotonic()
        res = self.result
        try:
            self._start_all(obs)
            self._follow(obs)
        except RunFailure as exc:
            res.error, res.failed_node = str(exc), exc.node
        except KeyboardInterrupt:
            res.error = "interrupted"
            raise
        finally:
            self.sim_end_wall = self.sim_end_wall or time.monotonic()
            with sigint_ignored():
                self._stop_all()
            self._collect(obs)
            res.wall_time_s = time.monotonic() - t0
            res.ok = res.error is None

    # -- starting ------------------------------------------------------------------------
    def _start_all(self, obs: Observer) -> None:
        sc = self.scenario
        listeners = [NODES[n] for n in sc.nodes if n != SIM_NODE and not NODES[n].drives_sim]
        drivers = [NODES[n] for n in sc.nodes if NODES[n].drives_sim]
        at_zero = [e for e in sc.events if e.at_s == 0.0]
        params: dict[str, dict[str, ParamValue]] = {
            name: {**NODES[name].defaults, **overrides} for name, overrides in sc.nodes.items()}
        # held before t = 0 until this process unpauses it, with the whole graph up and matched
        params[SIM_NODE]["start_paused"] = True
        for spec in drivers:  # events at 0 s are their start-up values
            params[spec.name].update({spec.event_params[e.kind]: e.value for e in at_zero
                                      if e.kind in spec.event_params})
        obs.events_of({e.kind for e in sc.events})  # before the nodes: they match it
        if sc.record:
            self.result.bag_dir = self.out / "bag"
            self._start([RECORDER], {RECORDER.name: {"bag_dir": str(self.result.bag_dir)}})
        # all at once (they take seconds to start): the paused sim publishes nothing of the
        # run until everyone has met everyone on an idle graph (DDS discovery takes up to
        # seconds here, 0.1-2.5 s measured, longer into a busy graph)
        shared = {name: group for group in sc.processes for name in group}
        for spec in [*listeners, NODES[SIM_NODE], *drivers]:
            if spec.name not in self.procs:
                group = shared.get(spec.name, (spec.name,))
                self._start([NODES[n] for n in group], params)
        everyone = [NODES[n] for n in sc.nodes]
        self._wait_up(obs, ([RECORDER] if sc.record else []) + everyone)
        if sc.record:
            self._wait_for_recorder(obs, everyone)
        self._wait_for_matches(obs, everyone)
        self._wait_for(obs, SIM_NODE, obs.hears_the_sim,
                       f"this process did not match {SIM_NODE}'s {TRUTH_ODOM}")
        if PLANNER_NODE in sc.nodes:
            self._wait_for(obs, PLANNER_NODE, lambda: bool(obs.active_modes),
                           f"no /exoter_planner/active_mode from {PLANNER_NODE} reached this "
                           "process")
        self._wait_for_the_sims_matches(obs)
        for event in at_zero:
            self._send(obs, event, wait_for_listener=bool(drivers or listeners))
        self._spin_until(obs, lambda: False, DISCOVERY_SETTLE_S, check_alive=False)
        self._unpause(obs)
        self.run_start_wall = time.monotonic()
        stops = [c for c, on in (("the end of the course", sc.stop_when.course_end),
                                 (f"no progress over {sc.stop_when.no_progress_s} s",
                                  sc.stop_when.no_progress_s is not None)) if on]
        processes = len({id(p) for p in self.procs.values()})
        self.log(f"all {processes} processes up; running {sc.duration_s} s of "
                 "simulated time" + (f" at most, until {' or '.join(stops)}" if stops else ""))

    def _unpause(self, obs: Observer) -> None:
        """Start the run: the sim's ~/unpause, asked every UNPAUSE_RETRY_S until its state at
        t = 0 reaches this process (a request or its answer can go to an endpoint not matched
        yet; the sim answers "waiting for matches" while its publishers have not matched every
        subscription on the graph, and "not paused" to a request after the one that started
        it). A first state later than t = 0 is a warning: the run's figures start there."""
        if not self._spin_until(obs, obs.unpause_ready, UP_TIMEOUT_S):
            self._fail_withlog_tail(SIM_NODE, f"{SIM_NODE}'s ~/unpause service did not appear "
                                    f"within {UP_TIMEOUT_S:.0f} s")
        deadline = time.monotonic() + UP_TIMEOUT_S
        said = ""
        while not obs.poses:
            answer = obs.request_unpause()
            self._spin_until(obs, lambda a=answer: a.done() or bool(obs.poses),  # type: ignore[misc]
                             UNPAUSE_ANSWER_S)
            if answer.done() and not obs.poses:
                reply = answer.result()
                if not reply.success and reply.message != said \
                        and not reply.message.startswith("not paused"):  # started meanwhile
                    said = reply.message
                    self.log(f"{SIM_NODE}: {said}")
            self._spin_until(obs, lambda: bool(obs.poses), UNPAUSE_RETRY_S)
            if not obs.poses and time.monotonic() > deadline:
                self._fail_withlog_tail(SIM_NODE, f"no {TRUTH_ODOM} from {SIM_NODE} reached "
                                        f"this process within {UP_TIMEOUT_S:.0f} s of "
                                        "unpausing it")
        first_ns = obs.poses[0].t_ns
        if first_ns != 0:
            self.log(f"warning: this process's first {TRUTH_ODOM} is at t = "
                     f"{first_ns * 1e-9:.3f} s, not 0: the run's figures start there")
        self.log(f"unpaused {SIM_NODE}: the run starts at t = 0")

    def _wait_for_the_sims_matches(self, obs: Observer) -> None:
        """Until the sim has said (``matched TOPIC: N subscription(s)``) that each of its state
        publishers has matched as many subscriptions as this process sees on the graph for
        its topic, this process's own among them. The listeners' lines say that they matched
        the sim; discovery is not symmetric, and a state the sim publishes before it has
        matched a subscription does not reach it. A warning if it has not within
        SIM_MATCH_TIMEOUT_S, the run goes on (the sim's own ~/unpause gate waits as well)."""
        sim, topics_of_sim = self.procs[SIM_NODE], NODES[SIM_NODE].up_topics
        gaps: list[str] = []

        def matched() -> bool:
            have = matched_counts(sim, SIM_NODE, of="subscription")
            gaps[:] = [f"{t} {have.get(t, 0)} of {n}" for t in topics_of_sim
                       if (n := obs.subscribers(t)) > have.get(t, 0)]
            return not gaps

        if not self._spin_until(obs, matched, SIM_MATCH_TIMEOUT_S):
            self.log(f"warning: {SIM_NODE} has not matched every subscription this process "
                     f"sees ({', '.join(gaps)}) after {SIM_MATCH_TIMEOUT_S:.0f} s; they may "
                     "miss the run's first states")

    def _wait_for_recorder(self, obs: Observer, specs: list[NodeSpec]) -> None:
        """Until the recorder says it is matched with the publishers of ``specs``' topics
        (its ``matched TOPIC`` log lines); a warning if it never is (the bag may then miss
        their first messages), the run goes on."""
        wanted = {topic for spec in specs for topic in spec.up_topics}
        recorder = self.procs[RECORDER.name]
        self._spin_until(obs, lambda: wanted <= matched_topics(recorder, RECORDER.name),
                         RECORDER_MATCH_TIMEOUT_S)
        missing = sorted(wanted - matched_topics(recorder, RECORDER.name))
        if missing:
            self.log(f"warning: {RECORDER.name} is not matched on {', '.join(missing)} after "
                     f"{RECORDER_MATCH_TIMEOUT_S:.0f} s; the bag may miss their first messages")

    def _wait_for_matches(self, obs: Observer, specs: list[NodeSpec]) -> None:
        """Until every node with ``matches`` has matched every publisher of those topics that
        the run's nodes publish (registry.match_targets: as many as publish it), by the
        node's ``matched TOPIC: N publisher(s)`` log lines. A node that does not within
        RECORDER_MATCH_TIMEOUT_S fails the run (it would miss the run's start)."""
        cdir = self.scenario.config_dir
        params = {spec.name: {**known_parameters(spec, cdir),
                              **self.scenario.nodes.get(spec.name, {})} for spec in specs}
        wanted = match_targets(specs, params, obs.published_topics())

        def missing() -> dict[str, list[str]]:
            gaps = {}
            for name, needed in wanted.items():
                have = matched_counts(self.procs[name], name)
                gaps[name] = [f"{t} ({have.get(t, 0)} of {n})" for t, n in sorted(needed.items())
                              if have.get(t, 0) < n]
            return {name: topics for name, topics in gaps.items() if topics}

        gaps: dict[str, list[str]] = {}

        def all_matched() -> bool:
            nonlocal gaps
            gaps = missing()  # one snapshot: the logs grow while the run waits
            return not gaps

        if not self._spin_until(obs, all_matched, RECORDER_MATCH_TIMEOUT_S):
            name, topics = next(iter(gaps.items()))
            self._fail_withlog_tail(name, f"{name} did not match the publishers of "
                                    f"{', '.join(topics)} within "
                                    f"{RECORDER_MATCH_TIMEOUT_S:.0f} s")

    def _wait_for(self, obs: Observer, name: str, done: Callable[[], bool],
                  failure: str) -> None:
        if not self._spin_until(obs, done, UP_TIMEOUT_S):
            self._fail_withlog_tail(name, f"{failure} within {UP_TIMEOUT_S:.0f} s")

    def _spin_until(self, obs: Observer, done: Callable[[], bool], timeout_s: float,
                    period_s: float = 0.05, check_alive: bool = True) -> bool:
        """The one way the runner waits: spin the observer (``period_s`` at a time) until
        ``done()`` or ``timeout_s`` of wall time have passed; whether it is done. With
        ``check_alive`` a process that died fails the run at once."""
        deadline = time.monotonic() + timeout_s
        while not done():
            if time.monotonic() > deadline:
                return False
            obs.spin_once(period_s)
            if check_alive:
                self._check_alive(obs)
        return True

    def _start(self, specs: list[NodeSpec], params: dict[str, dict[str, ParamValue]]) -> None:
        """Start ``specs`` in one process: a node alone as `ros2 run` would, several in an
        exoter_node_container (each node's parameter file, then one with the run's
        overrides, a section per node)."""
        label = process_label([s.name for s in specs])
        log_path = self.out / "logs" / f"{label}.log"
        files = [f for spec in specs
                 if (f := parameter_file(spec, self.scenario.config_dir)) is not None]
        for spec in specs:
            rec = self.result.nodes[spec.name]
            rec.params = dict(params.get(spec.name, {}))
            if len(specs) > 1:
                rec.process, rec.process_log = label, log_path
        if len(specs) == 1:
            spec = specs[0]
            proc = start_ros2_run(spec.package, spec.executable, params.get(spec.name, {}),
                                  self.domain_id, log_path, params_file=files[0] if files else None)
        else:
            overrides = self.out / "logs" / f"{label}.params.yaml"
            write_parameter_file(overrides, {s.name: params.get(s.name, {}) for s in specs})
            proc = start_ros2_run(CONTAINER_PACKAGE, CONTAINER_EXECUTABLE, None, self.domain_id,
                                  log_path, params_file=[*files, overrides],
                                  arguments=[s.name for s in specs])
        for spec in specs:
            self.procs[spec.name], self.specs[spec.name] = proc, spec
            self.result.nodes[spec.name].pid = proc.pid
        self.log(f"started {label} (pid {proc.pid}), log {log_path}")

    def _wait_up(self, obs: Observer, specs: list[NodeSpec]) -> None:
        waiting = list(specs)
        missing: dict[str, list[str]] = {}

        def all_up() -> bool:
            missing.clear()
            missing.update({spec.name: obs.missing(spec) for spec in waiting})
            for spec in [s for s in waiting if not missing[s.name]]:
                waiting.remove(spec)
                self.log(f"{spec.name} is up")
            return not waiting

        if not self._spin_until(obs, all_up, UP_TIMEOUT_S):
            spec = waiting[0]
            self._fail_withlog_tail(
                spec.name, f"{spec.name} did not come up within {UP_TIMEOUT_S:.0f} s "
                f"(missing on the graph: {', '.join(missing[spec.name])})")

    # -- the run -------------------------------------------------------------------------
    def _follow(self, obs: Observer) -> None:
        pending = deque(e for e in self.scenario.events if e.at_s > 0.0)
        last_ns, last_progress = obs.sim_ns, time.monotonic()
        next_intruder_check = time.monotonic()
        stop = StopCheck(self.scenario.stop_when, self.scenario.course)
        stopped: tuple[str, int, str] | None = None
        obs.timing = timing = PhaseTimer("observer")  # the run's span: from here to its end
        timing.tick()
        while obs.sim_ns < self.end_ns:
            obs.spin_once(0.02)
            t0 = time.perf_counter()
            self._check_alive(obs)
            if time.monotonic() >= next_intruder_check:
                next_intruder_check = time.monotonic() + INTRUDER_CHECK_S
                if obs.publishers(TRUTH_ODOM) > 1:
                    raise RunFailure(f"another process publishes {TRUTH_ODOM} on ROS_DOMAIN_ID "
                                     f"{self.domain_id}: the run's figures would mix two "
                                     "simulations")
            if stop.active and (stopped := stop.scan(obs.poses, self.end_ns)) is not None:
                self.end_ns = stopped[1]  # the run ends at that pose: figures up to it
                break
            now_ns = obs.sim_ns
            while pending and now_ns >= int(round(pending[0].at_s * 1e9)):
                self._send(obs, pending.popleft(), wait_for_listener=False)
            if now_ns != last_ns:
                last_ns, last_progress = now_ns, time.monotonic()
            elif time.monotonic() - last_progress > STALL_TIMEOUT_S:
                raise RunFailure(f"the graph stalled: no new {TRUTH_ODOM} for "
                                 f"{STALL_TIMEOUT_S:.0f} s "
                                 f"at simulation time {max(now_ns, 0) * 1e-9:.3f} s")
            timing.add("checks", time.perf_counter() - t0)
        self.sim_end_wall = time.monotonic()
        timing.tick()
        self.result.observer_timing = timing.summary()
        self.result.ended_by = "duration" if stopped is None else stopped[0]
        self._spin_until(obs, lambda: False, DRAIN_S, period_s=0.01, check_alive=False)
        if stopped is None:
            self.log(f"reached {self.scenario.duration_s} s of simulated time")
        else:
            self.log(f"t = {stopped[1] * 1e-9:.3f} s: {stopped[2]}; ending the run "
                     f"({stopped[0]})")

    def _send(self, obs: Observer, event: Event, wait_for_listener: bool) -> None:
        if wait_for_listener:  # before the sim starts: make sure the message gets there
            self._spin_until(obs, lambda: obs.listeners(event) > 0, LISTENER_TIMEOUT_S,
                             check_alive=False)
        obs.send(event)
        sent_at = max(obs.sim_ns, 0) * 1e-9
        self.result.events_sent.append(SentEvent(event, sent_at))
        self.log(f"t = {sent_at:.3f} s: sent {event.describe()} (scheduled at {event.at_s} s)")

    def _check_alive(self, obs: Observer) -> None:
        for proc, names in self._processes().items():
            code = proc.poll()
            if code is not None:
                for member in names:
                    self.result.nodes[member].died = True
                when = (f"at simulation time {obs.sim_ns * 1e-9:.3f} s" if obs.sim_ns >= 0
                        else "before the simulation started")
                name = blamed_node(proc.output(), names, code) if len(names) > 1 else names[0]
                if name is None:  # nothing in the log says which: the process is named, the
                    # record goes to its driver (the sim), with the whole process's log tail
                    holder = SIM_NODE if SIM_NODE in names else names[0]
                    rec = self.result.nodes[holder]
                    rec.last_log_lines = log_tail(proc.output())
                    rec.last_log_of = proc.log_path
                    raise RunFailure(f"{process_label(names)} {describe_exit(code)} {when}",
                                     node=holder)
                others = ", ".join(n for n in names if n != name)
                shared = f" (in the process it shared with {others})" if others else ""
                self._fail_withlog_tail(name, f"{name} {describe_exit(code)} {when}{shared}")

    def _processes(self) -> dict[NodeProcess, list[str]]:
        """Each process of the run and the nodes it runs, in start order."""
        out: dict[NodeProcess, list[str]] = {}
        for name, proc in self.procs.items():
            out.setdefault(proc, []).append(name)
        return out

    def _fail_withlog_tail(self, name: str, message: str) -> None:
        tail = log_tail(node_lines(self.procs[name].output(), name,
                                   len(self._processes()[self.procs[name]]) > 1))
        self.result.nodes[name].last_log_lines = tail
        self.result.nodes[name].last_log_of = self.result.nodes[name].log
        raise RunFailure(message, node=name)

    # -- stopping ------------------------------------------------------------------------
    def _stop_all(self) -> None:
        """In registry.stop_order: the drivers' processes first (the sim's, when they share
        it), then the listeners' in reverse start order, the sim's, the recorder's last; each
        process once."""
        order = stop_order(list(self.procs), {n for n, spec in self.specs.items()
                                              if spec.drives_sim})
        processes = self._processes()
        stopped: set[NodeProcess] = set()
        for name in order:
            proc = self.procs[name]
            if proc in stopped:
                continue
            names = processes[proc]
            stopped.add(proc)
            code = stop_process(proc, self.specs[name].stop_signal)
            label = process_label(names)
            self.log(f"{label} {'had died' if self.result.nodes[name].died else 'stopped'}: "
                     f"{describe_exit(code)}")
            for member in names:
                rec = self.result.nodes[member]
                rec.exit_code = code
                if code != 0 and not rec.died and self.result.error is None:
                    blamed = (blamed_node(proc.output(), names, code)
                              or (SIM_NODE if SIM_NODE in names else names[0]))
                    self.result.nodes[blamed].last_log_lines = log_tail(proc.output())
                    self.result.nodes[blamed].last_log_of = proc.log_path
                    self.result.error = f"{blamed} {describe_exit(code)} when stopped"
                    self.result.failed_node = blamed
            if len(names) > 1:
                split_process_log(proc.log_path, {n: self.result.nodes[n].log for n in names})

    def _collect(self, obs: Observer) -> None:
        res = self.result
        poses = [p for p in obs.poses if p.t_ns <= self.end_ns]
        if poses:
            res.start_pose, res.final_pose = poses[0], poses[-1]
            res.simulated_s = poses[-1].t_ns * 1e-9  # the simulation starts at 0
            if self.run_start_wall is not None and self.sim_end_wall is not None:
                wall = self.sim_end_wall - self.run_start_wall
                res.real_time_factor = res.simulated_s / wall if wall > 0 else None
            kept = len(poses)  # the observer's poses up to the run's end, and their arrival
            res.steady_real_time_factor = steady_real_time_factor(
                [p.t_ns for p in poses], obs.pose_wall[:kept])
        res.poses = poses
        res.currents = [c for c in obs.currents if c.t_ns <= self.end_ns]
        res.estimates = [e for e in obs.estimates if e.t_ns <= self.end_ns]
        res.decisions = [d for d in obs.decisions if d.t_ns <= self.end_ns]
        res.selector_switches = [d for d in obs.selector_switches if d.t_ns <= self.end_ns]
        res.initial_mode, switches = mode_switches(
            obs.active_modes, obs.gait_switches, self.end_ns)
        res.mode_switches = annotate_switches(
            switches, poses, res.selector_switches if self.scenario.has_selector else None,
            self.scenario.course)
        if res.bag_dir is not None and not res.bag_dir.is_dir() and res.error is None:
            res.error = f"the recorder left no bag in {res.bag_dir}"
            res.failed_node = RECORDER.name
