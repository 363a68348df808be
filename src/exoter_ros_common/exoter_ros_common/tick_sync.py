"""Synchronizing the estimator's inputs (ROS-free): the ticks by header stamp, the visual
odometry by when it was delivered.

The simulation publishes /joint_states and /imu with the same stamp each tick; the planner
stamps /exoter_planner/gait_state with the /joint_states stamp it answers. Each topic arrives
in its own order, so :class:`TickBuffer` collects the messages of a stamp and hands the ticks
out oldest first:

* a tick is **due** once it has /joint_states and /exoter_planner/gait_state and, for /imu,
  either the message or proof that it will not come: a later stamp already arrived on that
  topic (DDS keeps a writer's order), or ``max_wait_ticks`` newer ticks are due too (the IMU
  stopped), or the tick has waited ``max_wait_wall_s`` of wall time (the stream stopped). A
  missing /imu is then None: the cores report the gap;
* a tick without /joint_states or /exoter_planner/gait_state is **dropped** once the missing one
  cannot come any more (a later stamp arrived on its topic: e.g. the planner rejected that
  joint state and published no gait state for it) or ``max_wait_ticks`` newer ticks are
  due; never for wall time alone (a simulation waiting for the planner to start keeps its
  first tick);
* at most ``max_pending`` stamps are held: beyond, the oldest is handed out or dropped;
* a message stamped at or before the last handed-out tick is **stale** and dropped (the
  lockstep simulation republishes its state while it waits); a topic going back in time
  (older than the newest stamp seen on it) means a restarted publisher, e.g. the
  simulation: the buffer **restarts** empty.

Visual odometry is not part of a tick: an update arrives when its processing is done, late
by its latency and stamped with its capture time, a few times a second at most. The
:class:`VoQueue` holds each update (its ``t_delivery`` set by the node: the newest
/joint_states stamp at its arrival) until the first tick whose stamp is at or after its
delivery time and hands it to the pipeline just before that tick, so the estimator sees the
updates in the order an in-process run feeds them (an update delivered at a tick, then the
tick). An update stamped as one already taken (the lockstep simulation republishes) is stale;
one older than the newest taken means a restarted simulation.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from exoter_core.sensors.readings import VoSample

JOINT_STATES = "joint_states"
GAIT_STATE = "gait_state"
IMU = "imu"
VISUAL_ODOMETRY = "visual_odometry"  # not a tick topic: see VoQueue
REQUIRED = (JOINT_STATES, GAIT_STATE)
OPTIONAL = (IMU,)
TOPICS = REQUIRED + OPTIONAL

# add() results
ADDED = "added"
STALE = "stale"
RESTART = "restart"


@dataclass
class Tick:
    """The messages of one stamp, by topic key (:data:`TOPICS`)."""

    stamp_ns: int
    first_wall: float  # wall time (s) its first message arrived
    messages: dict[str, Any] = field(default_factory=dict)

    @property
    def has_required(self) -> bool:
        return all(k in self.messages for k in REQUIRED)

    def get(self, topic: str) -> Any:
        return self.messages.get(topic)


@dataclass
class TickBuffer:
    """Collects messages by stamp and hands out complete ticks in stamp order."""

    max_pending: int = 50
    max_wait_ticks: int = 10
    max_wait_wall_s: float = 1.0
    _pending: dict[int, Tick] = field(default_factory=dict)
    _latest: dict[str, int] = field(default_factory=dict)  # newest stamp seen per topic
    _last_out: int | None = None  # stamp of the last tick handed out or dropped

    def clear(self) -> None:
        self._pending.clear()
        self._latest.clear()
        self._last_out = None

    @property
    def pending(self) -> int:
        return len(self._pending)

    @property
    def last_stamp_ns(self) -> int | None:
        return self._last_out

    def add(self, topic: str, stamp_ns: int, msg: Any, wall: float) -> str:
        """File ``msg``; :data:`ADDED`, :data:`STALE` (dropped) or :data:`RESTART`."""
        if topic not in TOPICS:
            raise ValueError(f"unknown topic key {topic!r}; known: {list(TOPICS)}")
        result = ADDED
        latest = self._latest.get(topic)
        if latest is not None and stamp_ns < latest:
            self.clear()
            result = RESTART
        elif self._last_out is not None and stamp_ns <= self._last_out:
            return STALE
        self._latest[topic] = max(self._latest.get(topic, stamp_ns), stamp_ns)
        tick = self._pending.get(stamp_ns)
        if tick is None:
            tick = self._pending[stamp_ns] = Tick(stamp_ns, wall)
        tick.messages[topic] = msg  # a republished message replaces its copy
        return result

    def pop(self, wall: float) -> tuple[list[Tick], list[Tick]]:
        """The ticks now due (oldest first) and those dropped, as (due, dropped)."""
        due: list[Tick] = []
        dropped: list[Tick] = []
        while self._pending:
            stamp = min(self._pending)
            tick = self._pending[stamp]
            if tick.has_required:
                waiting = [k for k in OPTIONAL
                           if k not in tick.messages and self._latest.get(k, -1) <= stamp]
                if waiting and not self._forced(tick, wall):
                    break
                due.append(tick)
            else:
                gone = all(k in tick.messages or self._latest.get(k, -1) > stamp
                           for k in REQUIRED)
                if not gone and not self._forced(tick, None):
                    break
                dropped.append(tick)
            del self._pending[stamp]
            self._last_out = stamp
        return due, dropped

    def _forced(self, tick: Tick, wall: float | None) -> bool:
        """Waiting longer for ``tick`` is pointless: the buffer is full, enough newer ticks
        are complete, or (``wall`` given) it has waited long enough in wall time."""
        if len(self._pending) > self.max_pending:
            return True
        if wall is not None and wall - tick.first_wall >= self.max_wait_wall_s:
            return True
        newer_due = sum(1 for s, t in self._pending.items()
                        if s > tick.stamp_ns and t.has_required)
        return newer_due >= self.max_wait_ticks


@dataclass
class VoQueue:
    """Visual-odometry updates waiting for the tick they were delivered at (oldest first)."""

    _waiting: list[VoSample] = field(default_factory=list)
    _newest_capture: float | None = None  # t_capture of the newest update accepted

    def clear(self) -> None:
        self._waiting.clear()
        self._newest_capture = None

    @property
    def pending(self) -> int:
        return len(self._waiting)

    def add(self, sample: VoSample) -> str:
        """File ``sample``; :data:`ADDED`, :data:`STALE` (a repeated capture, dropped) or
        :data:`RESTART` (older than the newest: the queue restarts with it)."""
        result = ADDED
        newest = self._newest_capture
        if newest is not None and sample.t_capture < newest:
            self.clear()
            result = RESTART
        elif newest is not None and sample.t_capture == newest:
            return STALE
        self._newest_capture = sample.t_capture
        self._waiting.append(sample)
        self._waiting.sort(key=lambda s: (s.t_delivery, s.t_capture))
        return result

    def due(self, tick_t: float) -> list[VoSample]:
        """The updates delivered at or before the tick at ``tick_t`` (s), oldest first,
        removed from the queue."""
        out = [s for s in self._waiting if s.t_delivery <= tick_t]
        if out:
            self._waiting = self._waiting[len(out):]
        return out
