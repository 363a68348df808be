"""Conversions between ROS 2 messages and the estimator pipeline's inputs / outputs.

The keys of /exoter_slip_estimator/estimate are documented in
:mod:`exoter_slip_estimator.estimator_node` (:data:`ESTIMATE_KEYS` is their order).
"""

from __future__ import annotations

import math

from builtin_interfaces.msg import Time
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from nav_msgs.msg import Odometry
from sensor_msgs.msg import Imu, JointState

from exoter_core.slip_estimation import Pose2D
from exoter_core.slip_pipeline import (
    SOURCE_ND,
    GaitSample,
    GaitStateError,
    JointSample,
    SlipEstimate,
    TickInput,
    gait_sample,
    joint_sample,
)
from exoter_planner.conversions import parse_gait_state
from exoter_ros_common.diagnostics import status_array, status_values
from exoter_ros_common.stamps import ns_to_seconds, ns_to_stamp, stamp_ns  # noqa: F401 (re-exported)

STATUS_NAME = "exoter_slip_estimator"
HARDWARE_ID = "exoter"
ESTIMATE_KEYS = (
    "source",
    "sigma",
    "sigma_eq20",
    "rho",
    "slope_deg",
    "turn_radius_m",
    "turn_radius_measured_m",
    "speed_factor",
    "step_index",
    "step_start",
    "step_end",
    "d_min",
    "d_max",
    "d_w",
    "valid",
    "reason",
    "stepping_side",
    "corrected",
)
# The keys that apply to a normal-driving estimate; the others are "" in it.
ND_KEYS = frozenset({"source", "sigma", "rho", "slope_deg", "valid", "reason"})




# -- inputs ------------------------------------------------------------------------------------
def joint_sample_of(msg: JointState) -> JointSample:
    """Positions and efforts by name of a /joint_states message (shape checked)."""
    return joint_sample(list(msg.name), list(msg.position), list(msg.effort))


def pose_of(msg: Odometry) -> Pose2D:
    """The planar pose of base_link in odom (yaw from the orientation quaternion)."""
    p, q = msg.pose.pose.position, msg.pose.pose.orientation
    return Pose2D.from_pose((p.x, p.y, p.z), (q.x, q.y, q.z, q.w))


def specific_force_of(msg: Imu) -> tuple[float, float, float]:
    a = msg.linear_acceleration
    return float(a.x), float(a.y), float(a.z)


def gait_sample_of(msg: DiagnosticArray) -> GaitSample:
    """The mode, body speed and current step of a /exoter_planner/gait_state message."""
    try:
        values = parse_gait_state(msg)
    except KeyError as exc:
        raise GaitStateError(str(exc.args[0])) from None
    return gait_sample(values)


def tick_input(
    t_ns: int,
    joint_states: JointState,
    gait_state: DiagnosticArray,
    odom: Odometry | None,
    imu: Imu | None,
) -> TickInput:
    """One synchronized tick as the pipeline's input; GaitStateError for a bad gait state."""
    return TickInput(
        t=ns_to_seconds(t_ns),
        gait=gait_sample_of(gait_state),
        joints=joint_sample_of(joint_states),
        pose=pose_of(odom) if odom is not None else None,
        specific_force=specific_force_of(imu) if imu is not None else None,
    )


# -- outputs -----------------------------------------------------------------------------------
def _number(value: float) -> str:
    return repr(float(value))  # shortest text that reads back to the same double; nan, inf


def _time(t: float) -> str:
    return f"{t:.9f}" if math.isfinite(t) else ""


def estimate_values(est: SlipEstimate) -> dict[str, str]:
    """The KeyValue pairs of ``est`` in :data:`ESTIMATE_KEYS` order ("" where a key does not
    apply to the estimate's source)."""
    values = {
        "source": est.source,
        "sigma": _number(est.sigma),
        "sigma_eq20": _number(est.sigma_eq20),
        "rho": _number(est.rho),
        "slope_deg": _number(est.slope_deg),
        "turn_radius_m": _number(est.turn_radius_m),
        "turn_radius_measured_m": _number(est.turn_radius_measured_m),
        "speed_factor": _number(est.speed_factor),
        "step_index": "" if est.step_index is None else str(est.step_index),
        "step_start": _time(est.step_start),
        "step_end": _time(est.step_end),
        "d_min": _number(est.d_min),
        "d_max": _number(est.d_max),
        "d_w": _number(est.d_w),
        "valid": "true" if est.valid else "false",
        "reason": est.reason,
        "stepping_side": est.stepping_side,
        "corrected": "" if est.corrected is None else ("true" if est.corrected else "false"),
    }
    if est.source == SOURCE_ND:
        values = {k: (v if k in ND_KEYS else "") for k, v in values.items()}
    else:
        values["rho"] = ""
    return {k: values[k] for k in ESTIMATE_KEYS}


def estimate_message_text(est: SlipEstimate) -> str:
    """The status message: the reason of an invalid estimate, else "ok" (or its note)."""
    if not est.valid:
        return est.reason or "invalid"
    return est.note or "ok"


def estimate_msg(stamp: Time, est: SlipEstimate) -> DiagnosticArray:
    """One DiagnosticStatus ``exoter_slip_estimator``: OK when valid, WARN when not."""
    return status_array(stamp, STATUS_NAME,
                        DiagnosticStatus.OK if est.valid else DiagnosticStatus.WARN,
                        estimate_message_text(est), HARDWARE_ID, estimate_values(est))


def parse_estimate(msg: DiagnosticArray) -> dict[str, str]:
    """The key/value pairs of the ``exoter_slip_estimator`` status of an estimate message (for
    readers: the mode selector, a bag reader, tests). KeyError if the message has none."""
    return status_values(msg, STATUS_NAME)
