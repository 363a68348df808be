"""Synthetic inputs of the slip estimator (no simulation): ticks of straight normal driving
with a known slip, and accelerated wheel-walking steps of known geometry.

Each tick is a :class:`SyntheticTick` of plain values; the unit tests turn it into the
pipeline's :class:`TickInput` and its visual-odometry update (:meth:`SyntheticTick.feed`), the
fault graph test into ROS messages. The gait state is the planner's own
:class:`~exoter_core.onboard.planning.gait.GaitState`. The body pose comes as the ``ideal`` sensor
profile's visual odometry gives it: one update per tick, captured and delivered at the tick, exact
(``pose`` None: no update at that tick).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

from exoter_core.config import LEGS
from exoter_core.onboard.estimation.estimator_inputs import (
    TickInput,
    gait_sample_of_state,
    joint_sample,
)
from exoter_core.onboard.estimation.slip_estimate import SlipEstimate
from exoter_core.onboard.estimation.slip_pipeline import EstimatorPipeline
from exoter_core.onboard.planning.gait import NORMAL_DRIVING, WHEEL_WALKING, GaitState, StepRecord
from exoter_core.rover_model import walking_joint, wheel_joint
from exoter_core.sensors.readings import VoSample

PERIOD_S = 0.02
WHEEL_RADIUS = 0.07  # config/rover.yaml
LEG_LENGTH = 0.125
G = 9.81


@dataclass
class SyntheticTick:
    t_ns: int
    names: list[str]
    positions: list[float]
    efforts: list[float]
    pose: tuple[float, float, float] | None  # x, y, yaw
    force: tuple[float, float, float] | None
    gait: GaitState

    @property
    def t(self) -> float:
        sec, nanosec = divmod(self.t_ns, 1_000_000_000)
        return sec + nanosec / 1e9

    def tick_input(self) -> TickInput:
        return TickInput(
            self.t, gait_sample_of_state(self.gait),
            joint_sample(self.names, self.positions, self.efforts), self.force)

    def vo_sample(self) -> VoSample | None:
        """The tick's visual-odometry update (captured and delivered now; None: none)."""
        if self.pose is None:
            return None
        x, y, yaw = self.pose
        return VoSample(self.t, self.t, x, y, 0.0, yaw)

    def feed(self, pipeline: EstimatorPipeline) -> list[SlipEstimate]:
        """The tick into ``pipeline`` as the node and the in-process loops feed one: its
        odometry update first, then the tick."""
        vo = self.vo_sample()
        if vo is not None:
            pipeline.add_visual_odometry(vo)
        return pipeline.update(self.tick_input())


def joint_names() -> list[str]:
    return [*(wheel_joint(leg) for leg in LEGS), *(walking_joint(leg) for leg in LEGS)]


def gait_state(mode: str, step: StepRecord | None, speed: float = 0.08,
               last: StepRecord | None = None) -> GaitState:
    return GaitState(mode, mode, 1.0 if step else 0.0, 0.5, step, last, speed)


def nd_ticks(start_ns: int, n: int, sigma: float, x0: float = 0.0, wheel0: float = 0.0,
             wheel_speed: float = 0.08, torque: float = 0.5) -> list[SyntheticTick]:
    """Straight normal driving: wheels at ``wheel_speed`` (m/s at the rim), body at
    (1 - sigma) times that (Eq. 1), flat (specific force straight up)."""
    names = joint_names()
    out = []
    for k in range(n):
        dt = k * PERIOD_S
        angle = wheel0 + wheel_speed * dt / WHEEL_RADIUS
        out.append(SyntheticTick(
            start_ns + k * 20_000_000, names, [angle] * 6 + [0.0] * 6, [torque] * 6 + [0.0] * 6,
            (x0 + (1.0 - sigma) * wheel_speed * dt, 0.0, 0.0), (0.0, 0.0, G),
            gait_state(NORMAL_DRIVING, None)))
    return out


def accelerated_step(start_ns: int, index: int, factor: float, n: int = 30,
                     side: str = "right") -> list[SyntheticTick]:
    """One accelerated full step of ``n`` ticks, then the first tick of the next step (where
    the estimate is due). The stepping legs swing from +theta to -theta with
    l sin(theta) = 0.03 m (d_min = 0.06 m), their wheels roll 0.18 m (d_max = 0.24 m), the
    body advances 0.06 m straight (d_w = 0.12 m): Eq. 20 gives sigma = 2/3."""
    names = joint_names()
    stepping = ("fr", "mr", "rr") if side == "right" else ("fl", "ml", "rl")
    theta = math.asin(0.03 / LEG_LENGTH)
    step = StepRecord(index=index, bracing_side="left" if side == "right" else "right",
                      stepping_side=side, start=start_ns / 1e9, accelerated=True, factor=factor)
    out = []
    for k in range(n + 1):
        u = min(k, n) / n
        positions = {name: 0.0 for name in names}
        for leg in stepping:
            positions[walking_joint(leg)] = theta * (1 - 2 * u)
            positions[wheel_joint(leg)] = 0.18 * u / WHEEL_RADIUS
        t_ns = start_ns + k * 20_000_000
        if k < n:
            current, last = step, None
        else:  # the next step began: the planner reports this one as the last, with its end
            current = replace(step, index=index + 1, accelerated=False, factor=1.0,
                              start=t_ns / 1e9)
            last = replace(step, end=t_ns / 1e9)
        out.append(SyntheticTick(
            t_ns, names, [positions[name] for name in names],
            [0.3] * len(names), (0.06 * u, 0.0, 0.0), (0.0, 0.0, G),
            gait_state(WHEEL_WALKING, current, last=last)))
    return out
