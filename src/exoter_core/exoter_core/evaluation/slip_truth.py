"""The simulation's true slip under the rover (ROS-free): what ``ground_truth/slip`` carries.

Two "true" slips, because the estimator estimates one and the physics has the other:

* ``sigma``: Eq. 1 with the true body speed, ``1 - v / (r omega)``, ``v`` base_link's true
  velocity along its own x axis, ``r omega`` the wheels' mean rim speed relative to the body
  (the wheel angle of ``joint_states``: relative to the hub the remote centre of motion holds).
  It is the instantaneous normal-driving slip. While the legs walk Eq. 1 does not apply (the
  stepping wheels roll at 2 x_dot / r, the bracing ones are locked: Eqs. 12-16) and it is NaN,
  as when the wheels barely roll (``MIN_WHEEL_SPEED_MPS``). The legs walk when a walking
  joint moves or stands off 0 (normal driving holds the legs at 0; between two wheel-walking
  phases they stand at +-theta_s).
* ``sigma_steady``: the steady normal-driving slip the mode campaign measured on the terrain and
  slope under base_link (the BLM table's ``nd_slip``, :meth:`BlmTable.steady_nd_slip`): the
  quantity the estimator's estimates (both modes) and the mode selector's lookups are about,
  and the "true slip" of the traverse figures.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from exoter_core.geometry import rotation_matrix
from exoter_core.onboard.selection.blm_table import BlmTable
from exoter_core.world.ground import Ground
from exoter_core.world.sim import SimState

MIN_WHEEL_SPEED_MPS = 0.005  # below it Eq. 1 divides by almost nothing
WALKING_RATE_RADPS = 0.01  # a walking joint faster than this: the legs walk
WALKING_ANGLE_RAD = 0.02  # ... or further than this from 0, normal driving's leg angle


@dataclass(frozen=True)
class SlipTruth:
    t: float
    terrain_id: int
    slope_deg: float
    body_speed_mps: float
    wheel_speed_mps: float
    legs_walking: bool
    sigma: float
    sigma_steady: float


def slip_truth(state: SimState, ground: Ground, wheel_joints: tuple[str, ...],
               walking_joints: tuple[str, ...], wheel_radius: float,
               table: BlmTable | None) -> SlipTruth:
    """The true slip and ground under base_link at ``state``."""
    bx, by, _bz = state.base_position
    _h, _n, i = ground.at(float(bx), float(by))
    seg = ground.segments[i]
    forward = rotation_matrix(state.base_orientation_xyzw)[:, 0]  # base_link's x in odom
    v = float(np.dot(state.base_linear_velocity_world, forward))
    index = {n: k for k, n in enumerate(state.joint_names)}
    wheel = wheel_radius * float(np.mean([state.velocity[index[n]] for n in wheel_joints]))
    # walking: a leg swings, or stands off its normal-driving angle (0) between two phases
    walk = [index[n] for n in walking_joints]
    walking = bool(np.max(np.abs(state.velocity[walk])) > WALKING_RATE_RADPS
                   or np.max(np.abs(state.position[walk])) > WALKING_ANGLE_RAD)
    sigma = math.nan if walking or abs(wheel) < MIN_WHEEL_SPEED_MPS else 1.0 - v / wheel
    steady = table.steady_nd_slip(seg.terrain_id, seg.slope_deg) if table else math.nan
    return SlipTruth(state.t, int(seg.terrain_id), float(seg.slope_deg), v, wheel, walking,
                     sigma, steady)
