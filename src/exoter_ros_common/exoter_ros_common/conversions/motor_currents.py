"""``exoter_msgs/MotorCurrents`` (the simulation's ``motor_currents``) from exoter_core's
:class:`~exoter_core.sim.SimState`: per drive the motor current I = |tau| / (G e k) (DESIGN.md
section 6) and the charge integrated since the start, and their totals."""

from __future__ import annotations

from exoter_core.sim import SimState
from exoter_msgs.msg import MotorCurrents
from exoter_ros_common.stamps import to_stamp


def motor_currents_msg(state: SimState) -> MotorCurrents:
    """The drives' currents (A) and charges (A s) at ``state.t``, named as their joints."""
    current = state.drive_current.astype(float).tolist()
    charge = state.drive_charge.astype(float).tolist()
    msg = MotorCurrents(name=list(state.drive_names), current_a=current, charge_as=charge,
                        total_current_a=float(sum(current)), total_charge_as=float(sum(charge)))
    msg.header.stamp = to_stamp(state.t)
    return msg
