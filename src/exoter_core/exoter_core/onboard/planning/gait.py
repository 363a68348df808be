"""Motion planner core: normal driving and wheel walking (ROS-free).

Wheel walking is the side gait of DESIGN.md section 4: the three legs of one
side brace (wheels locked, legs swing backward and push the body, Eqs. 11-12)
while the other side steps (legs swing forward, wheels roll, Eqs. 14-16);
then the sides swap. The plan is written in the legs' horizontal offsets
``p = l sin(theta)`` (wheel behind the walking joint, Eq. 11/14):

* gait phase ``phi`` of the first side advances at ``lambda v / (2 d)``
  (``d = 2 l sin(theta_s)``: the body travels 2 d per cycle, one brace per side);
  ``lambda`` in [0, 1] engages the gait smoothly;
* bracing half: ``p`` rises linearly (``p_dot = lambda v``), so
  ``theta_dot = v / (l cos theta)`` (Eq. 12) and the wheel rate is 0;
* stepping half: ``p`` returns with a triangular ``p_dot`` (from +v to -3v and
  back) so the walking joints reverse within the drive's torque limit instead
  of jumping (the paper's Fig. 7 shows the peaks a jump causes). The legs swap
  at +-theta_s (so d_min = 2 l sin theta_s, Eq. 18); while reversing, a leg
  runs on by d/16 (theta up to 15.7 deg for theta_s = 13.9 deg);
* every wheel rolls at ``(v - p_dot) / r`` (Eq. 15 solved for the wheel with
  ``x_dot_b = v``): 0 while bracing, on average ``2 v / r`` while stepping
  (Eq. 16), ``v / r`` in normal driving;
* accelerated step (Section 3): the stepping wheels at k times that rate.

Steering (issue 14, :mod:`exoter_core.onboard.planning.steering`): the commanded yaw rate is a path
curvature kappa = omega / v_target (a point turn when v = 0); normal driving steers all
six wheels to its Ackermann angles and rolls them at their speeds, waiting while the
steering moves more than ``steering.settle_threshold_rad``; wheel walking steers the
stepping side (its wheel rates scaled by the Ackermann speed ratio) and holds the bracing
side's steering. The heading hold adds its correction from the onboard heading estimate
given to :meth:`GaitPlanner.update`. A straight command without a heading runs the code
path from before steering (the campaigns' outputs are byte-identical).

Entering wheel walking starts where both sides are at p = 0 (normal driving's
posture) and ramps ``lambda`` up over one step; leaving it starts at a step
boundary and ramps ``lambda`` down so the gait lands where both sides are at
p = 0 again. All commands then pass a slew limiter at a fraction of each
drive's ``tau_max / J_r``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from enum import StrEnum

from exoter_core.config import LEGS, ProjectConfig
from exoter_core.onboard.planning.steering import (
    HeadingHold,
    WheelBase,
    WheelCommands,
    limit_yaw_rate,
    steering_settled,
    wheel_commands,
)
from exoter_core.rover_model import joint_sets, steering_joint, walking_joint, wheel_joint

NORMAL_DRIVING = "normal_driving"
WHEEL_WALKING = "wheel_walking"
STOP = "stop"
MODES = (NORMAL_DRIVING, WHEEL_WALKING, STOP)
SIDES = {"left": ("fl", "ml", "rl"), "right": ("fr", "mr", "rr")}
NEUTRAL_TOLERANCE_RAD = 0.02


class Refusal(StrEnum):
    """Why the planner refuses a request or an input, as a code (the error's words say it
    for people)."""

    UNKNOWN_MODE = "unknown_mode"  # a locomotion mode it does not know
    BAD_SPEED = "bad_speed"  # a body speed that is not a finite number
    SPEED_OUT_OF_RANGE = "speed_out_of_range"  # outside [0, planner.max_body_speed]
    BAD_YAW_RATE = "bad_yaw_rate"  # a yaw rate that is not a finite number
    YAW_RATE_OUT_OF_RANGE = "yaw_rate_out_of_range"  # beyond steering.max_yaw_rate
    MALFORMED_JOINT_STATES = "malformed_joint_states"  # names and positions do not match
    JOINTS_MISSING = "joints_missing"  # joint states without a joint the planner needs
    JOINT_NOT_FINITE = "joint_not_finite"  # a non-finite joint position
    TIME_BACKWARDS = "time_backwards"  # an input older than the last one
    NOT_WALKING = "not_walking"  # an accelerated step asked for outside wheel walking


class PlannerInputError(ValueError):
    """A request or input the planner cannot act on: ``code`` says which kind, the message
    names the problem."""

    def __init__(self, code: Refusal, message: str) -> None:
        super().__init__(message)
        self.code = code


def bracing_offset_rate(v: float, gait_rate: float) -> float:
    """p_dot of a bracing leg (Eq. 11 differentiated): the body speed."""
    return gait_rate * v


def walking_joint_rate(p_dot: float, theta: float, leg_length: float) -> float:
    """theta_dot = p_dot / (l cos theta) (Eq. 12 for a bracing leg, Eq. 15 stepping)."""
    return p_dot / (leg_length * math.cos(theta))


def wheel_rate(body_speed: float, p_dot: float, wheel_radius: float) -> float:
    """Eq. 15 solved for the wheel: x_dot_w = x_dot_b - l theta_dot cos theta = v - p_dot."""
    return (body_speed - p_dot) / wheel_radius


def gait_offset(phi: float, d: float) -> tuple[float, float]:
    """(p, dp/dphi) of a leg at cycle phase ``phi``: brace on [0, 0.5), step on [0.5, 1)."""
    phi %= 1.0
    if phi < 0.5:
        return -d / 2 + 2 * d * phi, 2 * d
    u = (phi - 0.5) * 2.0  # stepping progress, 0..1
    if u < 0.5:
        return d / 2 + d * (u - 4 * u * u), 2 * d * (1 - 8 * u)
    w = 1.0 - u
    return -(d / 2 + d * (w - 4 * w * w)), 2 * d * (1 - 8 * w)


@dataclass
class StepRecord:
    index: int
    bracing_side: str
    stepping_side: str
    start: float
    end: float = math.nan
    accelerated: bool = False
    factor: float = 1.0
    full: bool = True  # a full step (not the half-steps of entry/exit)
    interrupted: bool = False  # cut short by a stop


@dataclass
class GaitState:
    requested_mode: str
    active_mode: str
    gait_rate: float
    phase: float  # within the current step, 0..1
    step: StepRecord | None
    last_step: StepRecord | None
    body_speed: float  # commanded
    yaw_rate: float = 0.0  # commanded to the wheels (rad/s), the heading hold's included
    waiting_for_steering: bool = False  # wheels held while the steering joints move
    # the onboard heading the update was given (rad, odom frame; NaN: none, open loop)
    heading_estimate: float = math.nan


@dataclass
class PlannerOutput:
    targets: dict[str, float]
    state: GaitState


@dataclass
class _Gait:
    phi: float = 0.25
    rate: float = 0.0  # lambda
    entering: bool = False
    exiting: bool = False
    landing: float = 0.0
    step: StepRecord | None = None
    last_step: StepRecord | None = None
    full_steps: int = 0
    steps: int = 0
    accelerate_next: bool = False


@dataclass
class GaitPlanner:
    """Velocity targets for every actuated joint from the mode, speed and joint angles."""

    config: ProjectConfig
    requested_mode: str = NORMAL_DRIVING
    _speed: float = field(init=False)
    _yaw_rate: float = field(init=False, default=0.0)
    _point_turn_rate: float = field(init=False, default=0.0)
    _kappa: float = field(init=False, default=0.0)  # the path curvature steered (1/m)
    _kappa_commanded: float = field(init=False, default=0.0)  # as commanded (1/m)
    _waiting: bool = field(init=False, default=False)  # the last period waited for steering
    _gait: _Gait = field(init=False, default_factory=_Gait)
    _body_speed: float = field(init=False, default=0.0)
    _last: dict[str, float] = field(init=False, default_factory=dict)
    _time: float | None = field(init=False, default=None)
    _last_output: PlannerOutput | None = field(init=False, default=None)

    def __post_init__(self) -> None:
        self.request_mode(self.requested_mode)
        loc = self.config.locomotion
        rover = self.config.rover
        self._speed = loc.planned_body_speed
        self._joints = joint_sets(rover)
        self._l = rover.leg_length
        self._r = rover.wheel_radius
        self._d = 2 * rover.leg_length * math.sin(loc.wheel_walking.step_amplitude)
        first = loc.wheel_walking.first_bracing_side
        self._side_a, self._side_b = (first, "right" if first == "left" else "left")
        frac = loc.planner.accel_limit_fraction
        self._accel = {
            name: frac * drive.max_torque / drive.reflected_inertia
            for names, drive in ((self._joints.wheels, rover.wheel_drive),
                                 (self._joints.walking, rover.walking_drive),
                                 (self._joints.steering, rover.steering_drive))
            for name in names
        }
        self._last = {n: 0.0 for n in self._joints.actuated}
        self._base = WheelBase.of(rover)
        st = loc.steering
        self._hold = HeadingHold(st.heading_gain, st.max_heading_correction)
        self._holding = st.heading_hold

    # -- requests ------------------------------------------------------------------------------
    @property
    def speed(self) -> float:
        return self._speed

    @property
    def step_length(self) -> float:
        """d_min of a full wheel-forward step: 2 l sin(theta_s) (Eq. 18)."""
        return self._d

    def request_mode(self, mode: str) -> None:
        if mode not in MODES:
            raise PlannerInputError(Refusal.UNKNOWN_MODE,
                                    f"unknown locomotion mode {mode!r}; known: {list(MODES)}")
        self.requested_mode = mode

    def set_speed(self, speed: float) -> None:
        limit = self.config.locomotion.planner.max_body_speed
        if (isinstance(speed, bool) or not isinstance(speed, (int, float))
                or not math.isfinite(speed)):
            raise PlannerInputError(Refusal.BAD_SPEED,
                                    f"body speed must be a finite number, got {speed!r}")
        if speed < 0.0 or speed > limit:
            raise PlannerInputError(
                Refusal.SPEED_OUT_OF_RANGE,
                f"body speed {speed} m/s outside [0, {limit}] m/s (backward driving is not "
                "supported; planner.max_body_speed_mps in config/locomotion.yaml)")
        self._speed = float(speed)

    @property
    def yaw_rate(self) -> float:
        """The commanded yaw rate (rad/s), as requested."""
        return self._yaw_rate

    @property
    def body_speed(self) -> float:
        """The body speed commanded in the last control period (the ramp included)."""
        return self._body_speed

    def set_yaw_rate(self, yaw_rate: float) -> None:
        """The commanded yaw rate (rad/s, counter-clockwise positive, REP-103): steered
        turns about the ICR (0, v / omega) while moving, a point turn at v = 0 in normal
        driving (:mod:`exoter_core.onboard.planning.steering`); tighter than the steering range
        allows is limited to its smallest turning radius."""
        limit = self.config.locomotion.steering.max_yaw_rate
        if (isinstance(yaw_rate, bool) or not isinstance(yaw_rate, (int, float))
                or not math.isfinite(yaw_rate)):
            raise PlannerInputError(Refusal.BAD_YAW_RATE,
                                    f"yaw rate must be a finite number, got {yaw_rate!r}")
        if abs(yaw_rate) > limit:
            raise PlannerInputError(
                Refusal.YAW_RATE_OUT_OF_RANGE,
                f"yaw rate {yaw_rate} rad/s outside [-{limit}, {limit}] rad/s "
                "(steering.max_yaw_rate_radps in config/locomotion.yaml)")
        self._yaw_rate = float(yaw_rate)

    def request_accelerated_step(self) -> Refusal | None:
        """Make the next full wheel-walking step an accelerated one: None when it will be,
        Refusal.NOT_WALKING when the planner is not walking (nor asked to)."""
        if WHEEL_WALKING not in (self.active_mode, self.requested_mode):
            return Refusal.NOT_WALKING
        self._gait.accelerate_next = True
        return None

    @property
    def active_mode(self) -> str:
        if self.requested_mode == STOP:
            return STOP
        g = self._gait
        return WHEEL_WALKING if (g.rate > 0.0 or g.entering) else NORMAL_DRIVING

    # -- the control step ----------------------------------------------------------------------
    def update(self, t: float, positions: dict[str, float],
               heading: float | None = None) -> PlannerOutput:
        """The commands for the control period starting at ``t`` given measured joint angles
        and, for the heading hold, the onboard heading estimate (rad, odom frame; None: no
        estimate, the yaw rate is commanded open loop)."""
        missing = [n for n in self._joints.walking + self._joints.steering if n not in positions]
        if missing:
            raise PlannerInputError(Refusal.JOINTS_MISSING,
                                    f"joint states miss joint(s) {missing}")
        bad = [n for n in self._joints.walking + self._joints.steering
               if not math.isfinite(positions[n])]
        if bad:
            raise PlannerInputError(Refusal.JOINT_NOT_FINITE,
                                    f"non-finite joint position for {bad}")
        if self._time is not None and t < self._time:
            raise PlannerInputError(Refusal.TIME_BACKWARDS,
                                    f"time went backwards ({self._time} s -> {t} s)")
        if self._time is not None and t == self._time and self._last_output is not None:
            return self._last_output  # the same control period again: the same answer
        first = self._time is None
        dt = 0.0 if self._time is None else t - self._time
        self._time = t
        loc = self.config.locomotion
        g = self._gait

        # body speed ramp (to 0 on stop)
        target_v = 0.0 if self.requested_mode == STOP else self._speed
        dv = loc.planner.body_accel * dt
        self._body_speed += max(-dv, min(dv, target_v - self._body_speed))
        v = self._body_speed
        turn = self._turn(dt, target_v, v, heading)

        walking_angles = [positions[walking_joint(leg)] for leg in LEGS]
        at_neutral = all(abs(a) < NEUTRAL_TOLERANCE_RAD for a in walking_angles)
        if (self.requested_mode == WHEEL_WALKING and g.rate == 0.0 and not g.entering
                and at_neutral):
            g.entering, g.exiting, g.phi = True, False, 0.25
        if self.requested_mode == NORMAL_DRIVING and (g.rate > 0.0 or g.entering):
            if not g.exiting:
                g.entering = False
                g.exiting = True
                g.landing = math.nan  # chosen at the next step boundary
        engaged = g.rate > 0.0 or g.entering

        if engaged:
            self._advance_gait(t, dt, v)
        targets, waiting = self._commands(positions, v, turn, engaged)
        self._waiting = waiting
        omega = turn.omega
        if waiting:  # the body speed ramps up again once the steering has settled
            self._body_speed = v = omega = 0.0
        limited = {}
        for name, value in targets.items():
            step = self._accel[name] * dt
            prev = self._last[name]
            limited[name] = prev + max(-step, min(step, value - prev)) if dt > 0 else value
        if first:
            limited = {n: 0.0 for n in targets}  # first call: start from rest
        self._last = limited
        step_phase = (g.phi % 0.5) * 2.0 if engaged else 0.0
        state = GaitState(self.requested_mode, self.active_mode, g.rate, step_phase, g.step,
                          g.last_step, v, omega, waiting,
                          math.nan if heading is None else float(heading))
        self._last_output = PlannerOutput(limited, state)
        return self._last_output

    def restart(self) -> None:
        """Start afresh, as a new planner, keeping the mode and speed requests: for a time
        that went back (a restarted simulation, a bag replayed again)."""
        self._gait = _Gait()
        self._last = {n: 0.0 for n in self._joints.actuated}
        self._body_speed = 0.0
        self._time = None
        self._last_output = None
        self._hold.reset()
        self._point_turn_rate = 0.0
        self._kappa = self._kappa_commanded = 0.0
        self._waiting = False

    def hold(self, t: float) -> None:
        """Record that the rover was commanded to rest at ``t`` (e.g. after a rejected input).

        The next :meth:`update` then ramps up from rest within the slew limits.
        """
        self._last = {n: 0.0 for n in self._last}
        self._body_speed = 0.0
        self._time = t if self._time is None else max(self._time, t)
        self._last_output = None

    def _turn(self, dt: float, target_v: float, v: float,
              heading: float | None) -> WheelCommands:
        """This period's wheel commands: the steering angles of the commanded turn and the
        wheel speeds at the ramped body speed ``v``.

        Moving (target speed > 0), the command is a path curvature kappa = omega / v_target
        (limited to 1 / R_min) that the ramped speed follows, omega = kappa v, so a speed
        ramp does not change the steering; standing (v_target = 0) it is a point turn whose
        yaw rate ramps at ``body_accel / r_max`` (r_max: the farthest wheel from base_link);
        wheel walking turns only while moving (the gait stands still at v = 0). The heading
        hold adds its correction to omega. While the wheels wait for the steering (the last
        period waited) the rover is commanded to rest: the hold's reference follows the
        estimate and the point turn's ramp holds, so neither runs ahead of the motion."""
        loc = self.config.locomotion
        g = self._gait
        walking = g.rate > 0.0 or g.entering
        omega_target = (0.0 if self.requested_mode == STOP or (walking and target_v == 0.0)
                        else self._yaw_rate)
        if target_v > 0.0:
            self._point_turn_rate = 0.0
            kappa_cmd = limit_yaw_rate(target_v, omega_target, self._base) / target_v
            omega = kappa_cmd * v
        else:
            self._kappa = kappa_cmd = 0.0
            if not self._waiting:
                reach = max(math.hypot(x, y) for x, y in self._base.positions.values())
                step = loc.planner.body_accel / reach * dt
                self._point_turn_rate += max(-step,
                                             min(step, omega_target - self._point_turn_rate))
            omega = self._point_turn_rate
        if self._holding:
            moving_v, moving_omega = (0.0, 0.0) if self._waiting else (v, omega)
            correction = (self._hold.update(dt, moving_v, moving_omega, heading)
                          - moving_omega)
        else:
            correction = 0.0
        if target_v > 0.0:
            # the correction as a curvature at the target speed: the steering does not
            # depend on the ramp
            goal = limit_yaw_rate(target_v, kappa_cmd * target_v + correction,
                                  self._base) / target_v
            kappa = self._kappa = self._steer_curvature(dt, goal, kappa_cmd)
            angles = wheel_commands(target_v, kappa * target_v, self._base).angles
            omega = kappa * v
        else:
            omega += correction
            angles = wheel_commands(0.0, omega, self._base).angles if omega != 0.0 else {
                leg: 0.0 for leg in self._base.positions}
        # the steering angles of the turn (all 0 straight), the wheel speeds at the ramp
        return WheelCommands(angles, wheel_commands(v, omega, self._base).speeds, v, omega)

    def _steer_curvature(self, dt: float, goal: float, commanded: float) -> float:
        """The curvature steered towards ``goal`` (the commanded curvature plus the heading
        hold's correction): a change of the *commanded* curvature that would turn the front
        wheels by more than ``steering.settle_threshold_rad`` is taken at once (steer, then
        drive: the wheels wait, :meth:`_commands`); anything else, the hold's corrections
        included, is slewed so the front wheels' angles move at half the steering rate
        limit, and the wheels drive on while the steering follows."""
        st = self.config.locomotion.steering
        front = max(abs(x) for x, _y in self._base.positions.values())
        jump = abs(commanded - self._kappa_commanded) * front > st.settle_threshold
        self._kappa_commanded = commanded
        if jump:
            return goal
        change = goal - self._kappa
        step = 0.5 * st.max_steering_rate / front * dt
        return self._kappa + max(-step, min(step, change))

    def _advance_gait(self, t: float, dt: float, v: float) -> None:
        g = self._gait
        d = self._d
        period_step = d / self._speed if self._speed > 0 else math.inf
        if g.entering:
            g.rate = min(1.0, g.rate + dt / period_step) if dt > 0 else g.rate
            if g.step is None:
                self._start_step(t, full=False)
        old_phi = g.phi
        if g.exiting and not math.isnan(g.landing):
            remaining = max(g.landing - g.phi, 0.0)
            g.rate = min(g.rate, 2.0 * math.sqrt(remaining))
        g.phi += g.rate * v * dt / (2 * d)
        if g.exiting and not math.isnan(g.landing) and g.phi >= g.landing - 1e-9:
            g.phi = g.landing
            g.rate = 0.0
            g.exiting = False
            self._end_step(t)
            g.step = None
            return
        if g.step is not None and self.requested_mode == STOP and v == 0.0 and dt > 0:
            g.step.interrupted = True
        # step boundaries at phi = k / 2
        if math.floor(g.phi * 2.0) > math.floor(old_phi * 2.0):
            self._end_step(t)
            if g.entering and g.rate >= 1.0:
                g.entering = False
            if g.exiting and math.isnan(g.landing):
                g.landing = math.floor(g.phi * 2.0) / 2.0 + 0.25
                self._start_step(t, full=False)
            else:
                self._start_step(t, full=not g.entering and not g.exiting)

    def _start_step(self, t: float, full: bool) -> None:
        g = self._gait
        ww = self.config.locomotion.wheel_walking
        # side A braces on phi in [k, k + 0.5)
        a_braces = (g.phi % 1.0) < 0.5
        bracing, stepping = ((self._side_a, self._side_b) if a_braces
                             else (self._side_b, self._side_a))
        accelerated = False
        if full and self.requested_mode != STOP:
            g.full_steps += 1
            n = ww.accelerated_step_every
            accelerated = g.accelerate_next or (n > 0 and g.full_steps % n == 0)
            if accelerated:
                g.accelerate_next = False
        g.step = StepRecord(index=g.steps, bracing_side=bracing, stepping_side=stepping,
                            start=t, accelerated=accelerated,
                            factor=ww.accelerated_step_factor if accelerated else 1.0, full=full)
        g.steps += 1

    def _end_step(self, t: float) -> None:
        g = self._gait
        if g.step is not None:
            g.step.end = t
            g.last_step = g.step

    def _commands(self, positions: dict[str, float], v: float, turn: WheelCommands,
                  engaged: bool) -> tuple[dict[str, float], bool]:
        """Joint velocity targets, and whether the wheels wait for the steering.

        Normal driving: the steering joints go to the Ackermann angles of (v, omega) at the
        steering rate limit, the wheels roll at their speeds along their headings
        (:func:`~exoter_core.onboard.planning.steering.wheel_commands`), and stop while a steering
        joint is farther than ``steering.settle_threshold_rad`` from its angle. Wheel walking: the
        stepping side steers to those angles (its wheels roll, Eq. 15, scaled by the Ackermann speed
        ratio s_i / v), the bracing side's steering holds still (its wheels are locked in the soil,
        turning them would scrub); the gait does not wait."""
        loc = self.config.locomotion
        gain = loc.planner.joint_position_gain
        cap = loc.planner.neutral_return_speed
        max_steer = loc.steering.max_steering_rate
        g = self._gait
        wc = turn
        turning = any(a != 0.0 for a in wc.angles.values())
        out: dict[str, float] = {}
        stepping = SIDES[g.step.stepping_side] if (engaged and g.step is not None) else ()
        steer_targets: dict[str, float] = {}
        for name in self._joints.steering:
            leg = name.split("_", 1)[0]
            pos = positions[name]
            if not turning:  # straight: back to 0 (the commands before steering existed)
                out[name] = max(-cap, min(cap, -gain * pos))
                steer_targets[leg] = 0.0
            elif engaged and leg not in stepping:
                out[name] = 0.0
            else:
                steer_targets[leg] = wc.angles[leg]
                out[name] = max(-max_steer, min(max_steer, gain * (wc.angles[leg] - pos)))
        measured = {leg: positions[steering_joint(leg)] for leg in steer_targets}
        waiting = (not engaged and turning
                   and not steering_settled(steer_targets, measured,
                                            loc.steering.settle_threshold))
        for leg in LEGS:
            theta = positions[walking_joint(leg)]
            if not engaged:
                out[walking_joint(leg)] = max(-cap, min(cap, -gain * theta))
                out[wheel_joint(leg)] = 0.0 if waiting else wc.speeds[leg] / self._r
                continue
            phi = g.phi if leg in SIDES[self._side_a] else g.phi + 0.5
            p, dp_dphi = gait_offset(phi, self._d)
            p_dot = dp_dphi * g.rate * v / (2 * self._d)
            theta_ref = math.asin(max(-1.0, min(1.0, p / self._l)))
            out[walking_joint(leg)] = (walking_joint_rate(p_dot, theta_ref, self._l)
                                       + gain * (theta_ref - theta))
            rate = wheel_rate(v, p_dot, self._r)
            if turning and v > 0.0:
                rate *= wc.speeds[leg] / v
            step = g.step
            if step is not None and step.accelerated and leg in SIDES[step.stepping_side]:
                rate *= step.factor
            out[wheel_joint(leg)] = rate
        return out, waiting
