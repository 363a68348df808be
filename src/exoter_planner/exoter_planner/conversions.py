"""Conversions between the planner's ROS 2 messages and exoter_core's planner inputs / outputs.

The gait state it publishes (exoter_msgs/GaitState) is converted where every reader finds
it: :mod:`exoter_ros_common.conversions.gait_state`.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from builtin_interfaces.msg import Time
from sensor_msgs.msg import JointState

from exoter_core.onboard.planning.gait import PlannerInputError, Refusal
from exoter_ros_common.stamps import stamp_ns, stamp_seconds  # noqa: F401 (re-exported)


def joint_positions(msg: JointState) -> dict[str, float]:
    """Joint angles by name from a /joint_states message.

    Checks the message's shape (one position per name, no name twice); which joints the
    planner needs, and their finiteness, is the core's business (:class:`PlannerInputError`).
    """
    names: Sequence[str] = list(msg.name)
    positions = list(msg.position)
    if len(positions) != len(names):
        raise PlannerInputError(
            Refusal.MALFORMED_JOINT_STATES,
            f"{len(names)} joint names but {len(positions)} positions "
            "(position must have one entry per name)"
        )
    out = dict(zip(names, (float(p) for p in positions), strict=True))
    if len(out) != len(names):
        twice = sorted({n for n in names if names.count(n) > 1})
        raise PlannerInputError(Refusal.MALFORMED_JOINT_STATES, f"joint(s) {twice} named twice")
    return out


def joint_command_msg(
    stamp: Time, names: Sequence[str], targets: Mapping[str, float]
) -> JointState:
    """A /joint_commands message: the velocity target (rad/s) of every joint in ``names``."""
    msg = JointState()
    msg.header.stamp = stamp
    msg.name = list(names)
    msg.velocity = [float(targets[n]) for n in names]
    return msg


def zero_command_msg(stamp: Time, names: Sequence[str]) -> JointState:
    """All-zero velocities: the safe answer (the rover stops) to a state the planner rejects."""
    return joint_command_msg(stamp, names, dict.fromkeys(names, 0.0))
