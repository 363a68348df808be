"""Answering /joint_states stamped t with the IMU sample stamped t (ROS-free).

With the heading hold on, the planner's answer to the state stamped t uses the onboard
heading, which integrates the gyro up to the IMU sample stamped t; the simulation publishes
both each tick, on two topics, so they arrive in either order and a planner that answered
at once would use the sample of t on one run and only that of t - 1 on the next (and feed
the gyro the body speed of the wrong tick). :class:`ImuGate` holds the answer to a state
until its IMU sample has been fed, as the in-process loop (``exoter_core.evaluation.traverse``)
does, so a lockstep run is the same run every time.

A held state is released:

* by the IMU sample of its stamp, once it has been fed (:meth:`ImuGate.due_after_imu`);
* by a later IMU stamp, before that sample is fed (:meth:`ImuGate.due_before_imu`): the
  sample of the held stamp will not come (DDS keeps a writer's order);
* by a later /joint_states stamp, or by the same state republished (a lockstep simulation
  waiting) once it has been held ``max_wait_wall_s`` of wall time: the IMU stream stopped.
  The gate then answers at once until an IMU sample arrives again, so a rover without an IMU
  (or one that lost it) is answered without delay.

A state older than the newest one seen is a restarted simulation: the gate starts again (an
IMU stamp newer than that state is the old run's and is forgotten), so the new run's first
state waits for its own sample too.

Disabled (the heading hold off, the IMU not used for the answer), every state is answered
when it arrives.

Every state answered without its IMU sample while the gate is enabled is counted
(:attr:`ImuGate.released_without_sample`, with the last reason in :attr:`ImuGate.last_release`):
it is where a lockstep run could stop repeating, so the planner logs it and reports the count
on /diagnostics; it is never silent.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Generic, TypeVar

T = TypeVar("T")

MAX_WAIT_WALL_S = 1.0  # as the slip estimator's tick buffer (exoter_ros_common.tick_sync)


@dataclass
class _Held(Generic[T]):
    stamp_ns: int
    item: T
    since_wall: float


class ImuGate(Generic[T]):
    """At most one held state; ``item`` is whatever the caller answers (its message)."""

    def __init__(self, enabled: bool = True, max_wait_wall_s: float = MAX_WAIT_WALL_S,
                 sample: str = "/imu") -> None:
        self.enabled = enabled
        self.sample = sample  # what it waits for, in its log lines (the same rule for any)
        self.max_wait_wall_s = max_wait_wall_s
        self._held: _Held[T] | None = None
        self._imu_ns: int | None = None  # the last IMU stamp fed
        self._imu_lost = False  # a state was released without its sample: do not wait
        self._newest_ns: int | None = None  # the newest /joint_states stamp seen
        self.released_without_sample = 0  # states answered without their IMU sample
        self.last_release = ""  # why the last one was

    @property
    def holding(self) -> int | None:
        """The stamp of the held state, or None."""
        return None if self._held is None else self._held.stamp_ns

    def on_joint_states(self, stamp_ns: int, item: T, wall: float) -> list[T]:
        """The states to answer now, oldest first (``item`` among them or held)."""
        due: list[T] = []
        if self._newest_ns is not None and stamp_ns < self._newest_ns:
            # a restarted simulation: a held state is moot, and an IMU stamp newer than
            # this state is the old run's (the new run's first sample may have come first)
            self._held = None
            self._imu_lost = False
            if self._imu_ns is not None and self._imu_ns > stamp_ns:
                self._imu_ns = None
        self._newest_ns = stamp_ns
        held = self._held
        if held is not None:
            if stamp_ns == held.stamp_ns:  # republished while waiting
                if wall - held.since_wall < self.max_wait_wall_s:
                    return []
                self._imu_lost = True
                self._held = None
                self._released(held.stamp_ns, f"no {self.sample} within "
                               f"{self.max_wait_wall_s:g} s of wall time (the state "
                               "republished)")
                return [held.item]
            self._held = None  # a later state (an older one restarted the gate above):
            self._imu_lost = True  # the held one's IMU sample did not come before it
            self._released(held.stamp_ns, f"a later /joint_states came before its "
                           f"{self.sample}")
            due.append(held.item)
        if not self.enabled or self._imu_lost or (
                self._imu_ns is not None and self._imu_ns >= stamp_ns):
            if self.enabled and self._imu_lost:
                self._released(stamp_ns, f"the {self.sample} stream stopped")
            due.append(item)
        else:
            self._held = _Held(stamp_ns, item, wall)
        return due

    def due_before_imu(self, stamp_ns: int) -> list[T]:
        """The states to answer before the IMU sample stamped ``stamp_ns`` is fed."""
        self._imu_lost = False
        held = self._held
        if held is not None and held.stamp_ns < stamp_ns:
            self._held = None
            self._released(held.stamp_ns, f"a later {self.sample} (stamped {stamp_ns} ns) came "
                           "instead of its own")
            return [held.item]
        return []

    def release(self, why: str) -> list[T]:
        """The held state, released now without its sample (counted, with ``why``); [] when
        none is held. For a caller whose key is not the state's own stamp, which the gate
        cannot tell a later state by."""
        held = self._held
        if held is None:
            return []
        self._held = None
        self._released(held.stamp_ns, why)
        return [held.item]

    def _released(self, stamp_ns: int, why: str) -> None:
        self.released_without_sample += 1
        self.last_release = (f"state stamped {stamp_ns} ns answered without its {self.sample}: "
                             f"{why}")

    def due_after_imu(self, stamp_ns: int) -> list[T]:
        """The states to answer once the IMU sample stamped ``stamp_ns`` was fed (or found
        unusable)."""
        self._imu_ns = stamp_ns  # the writer's newest (an older one: a restarted simulation)
        held = self._held
        if held is not None and held.stamp_ns == stamp_ns:
            self._held = None
            return [held.item]
        return []
