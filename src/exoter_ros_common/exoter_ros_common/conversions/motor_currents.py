"""``exoter_msgs/MotorCurrents``: per drive the motor current and the charge integrated since
the start, and their totals, named as the drives' joints.

Two publishers of the simulation use it: ``motor_currents`` carries what the rover's current
sensing gives (:func:`sensed_motor_currents_msg`, from the sensor readings: noise, ADC, the
drive's filter, the charge integrated onboard; NaN for a drive whose reading dropped out, and
then NaN in the totals), ``ground_truth/motor_currents`` the simulation's true ones
(:func:`motor_currents_msg`, I = |tau| / (G e k), DESIGN.md section 6), for evaluation only.
"""

from __future__ import annotations

from collections.abc import Sequence

from exoter_core.sensors.readings import SensorReadings
from exoter_core.world.sim import SimState
from exoter_msgs.msg import MotorCurrents
from exoter_ros_common.stamps import to_stamp


def currents_msg(t: float, names: Sequence[str], current: Sequence[float],
                 charge: Sequence[float]) -> MotorCurrents:
    """The message of currents (A) and charges (A s) at ``t``, with their sums."""
    current = [float(c) for c in current]
    charge = [float(q) for q in charge]
    msg = MotorCurrents(name=list(names), current_a=current, charge_as=charge,
                        total_current_a=float(sum(current)), total_charge_as=float(sum(charge)))
    msg.header.stamp = to_stamp(t)
    return msg


def motor_currents_msg(state: SimState) -> MotorCurrents:
    """The drives' true currents (A) and charges (A s) at ``state.t`` (ground truth)."""
    return currents_msg(state.t, state.drive_names, state.drive_current.tolist(),
                        state.drive_charge.tolist())


def sensed_motor_currents_msg(readings: SensorReadings) -> MotorCurrents:
    """The drives' sensed currents (A) and onboard-integrated charges (A s) at
    ``readings.t``."""
    return currents_msg(readings.t, readings.drive_names, readings.drive_current.tolist(),
                        readings.drive_charge.tolist())
