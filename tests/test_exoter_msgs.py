"""The interface package exoter_msgs as built by `make setup` (ament_cmake + rosidl against the
PyPI wheels): its .msg files vs the generated Python classes, CDR round trips, one message over
DDS between two contexts, and its definitions in bags (the project's writer, read back by
rosbags)."""

from __future__ import annotations

import json
import math
import re
from pathlib import Path

import pytest
from rclpy.serialization import deserialize_message, serialize_message
from ros_helpers import REPO_ROOT, TestNode
from rosbags.highlevel import AnyReader
from rosbags.typesys import Stores, get_types_from_msg, get_typestore

from exoter_bag.storage import qos as qos_mod
from exoter_bag.storage.msgdefs import DELIMITER, full_definition
from exoter_bag.storage.writer import BagWriter
from exoter_core.onboard.estimation.slip_estimate import InvalidReason
from exoter_core.onboard.selection.mode_selection import DecisionCode
from exoter_msgs.msg import (
    EstimatorTick,
    GaitState,
    ModeCommand,
    ModeDecision,
    MotorCurrents,
    SlipEstimate,
    SlipTruth,
    WheelWalkingStep,
)

MSG_DIR = REPO_ROOT / "src" / "exoter_msgs" / "msg"
CLASSES = {c.__name__: c for c in (WheelWalkingStep, GaitState, SlipEstimate, ModeDecision,
                                   MotorCurrents, SlipTruth, EstimatorTick, ModeCommand)}

# The interface as specified: field names in order, and the constants.
EXPECTED_FIELDS = {
    "WheelWalkingStep": ["index", "bracing_side", "stepping_side", "start_time_s", "end_time_s",
                         "accelerated", "accel_factor", "full", "interrupted"],
    "GaitState": ["header", "requested_mode", "active_mode", "gait_rate", "body_speed_mps",
                  "yaw_rate_radps", "waiting_for_steering", "heading_estimate_rad", "in_step",
                  "step", "step_phase", "has_last_step", "last_step"],
    "SlipEstimate": ["header", "source", "valid", "reason", "reason_code", "routine", "note",
                     "sigma",
                     "sigma_std", "sigma_eq20", "rho", "rho_std", "slope_deg", "slope_std_deg",
                     "turn_radius_m", "turn_radius_measured_m",
                     "speed_factor", "step_index", "step_start_s", "step_end_s", "d_min_m",
                     "d_max_m", "d_w_m", "stepping_side", "corrected"],
    "ModeDecision": ["header", "mode", "switched", "active_mode", "request_step", "code",
                     "estimate_reason_code", "reason",
                     "has_lookup", "sigma", "slope_deg", "slope_clamped", "terrain_coord",
                     "saturated", "nearest_terrain", "nearest_slope_deg", "speed_nd_mps",
                     "speed_ww_mps", "current_nd_a", "current_ww_a", "av_nd_as_per_m",
                     "av_ww_as_per_m", "blm_as_per_m"],
    "MotorCurrents": ["header", "name", "current_a", "charge_as", "total_current_a",
                      "total_charge_as"],
    "SlipTruth": ["header", "terrain_id", "slope_deg", "body_speed_mps", "wheel_speed_mps",
                  "legs_walking", "sigma", "sigma_steady"],
    "EstimatorTick": ["header", "active_mode", "estimates", "visual_odometry"],
    "ModeCommand": ["header", "mode", "switched", "request_accelerated_step"],
}
EXPECTED_CONSTANTS = {
    "GaitState": {"NORMAL_DRIVING": "normal_driving", "WHEEL_WALKING": "wheel_walking",
                  "STOP": "stop"},
    "SlipEstimate": {"SOURCE_NORMAL_DRIVING": "normal_driving",
                     "SOURCE_WHEEL_WALKING_STEP": "wheel_walking_step"}
                    | {f"REASON_{c.name}": c.value for c in InvalidReason if c.value},
    "ModeDecision": {f"CODE_{c.name}": c.value for c in DecisionCode},
    "ModeCommand": {"NORMAL_DRIVING": "normal_driving", "WHEEL_WALKING": "wheel_walking",
                    "STOP": "stop"},
}

# .msg type -> the type string of get_fields_and_field_types()
_PY_TYPES = {"float64": "double", "bool": "boolean", "int32": "int32", "string": "string"}
_LINE = re.compile(r"^(?P<type>[A-Za-z0-9_/]+)(?P<array>\[\])?\s+(?P<name>[A-Za-z0-9_]+)"
                   r"(?:=(?P<value>\S+))?\s*(?:#\s*(?P<comment>.*))?$")


def parse_msg(path: Path) -> tuple[dict[str, str], dict[str, str], dict[str, str]]:
    """(fields -> python type string, constants -> value, fields -> comment) of a .msg file."""
    fields: dict[str, str] = {}
    constants: dict[str, str] = {}
    comments: dict[str, str] = {}
    for raw in path.read_text(encoding="utf-8").splitlines():
        line = raw.strip()
        if not line or line.startswith("#"):
            continue
        m = _LINE.match(line)
        assert m, f"{path.name}: cannot parse {raw!r}"
        if m["value"] is not None:
            constants[m["name"]] = m["value"]
            continue
        base = m["type"]
        if base in _PY_TYPES:
            py = _PY_TYPES[base]
        else:
            py = base if "/" in base else f"exoter_msgs/{base}"
        fields[m["name"]] = f"sequence<{py}>" if m["array"] else py
        comments[m["name"]] = m["comment"] or ""
    return fields, constants, comments


def _step(index: int = 4, side: str = "left") -> WheelWalkingStep:
    other = "right" if side == "left" else "left"
    return WheelWalkingStep(index=index, bracing_side=other, stepping_side=side,
                            start_time_s=12.5, end_time_s=14.25, accelerated=True,
                            accel_factor=1.6, full=True, interrupted=False)


def _gait_state() -> GaitState:
    msg = GaitState(requested_mode=GaitState.WHEEL_WALKING, active_mode=GaitState.WHEEL_WALKING,
                    gait_rate=0.75, body_speed_mps=0.02, in_step=True, step=_step(5, "right"),
                    step_phase=0.4, has_last_step=True, last_step=_step(4, "left"))
    msg.header.stamp.sec, msg.header.stamp.nanosec = 14, 300_000_000
    msg.header.frame_id = "base_link"
    return msg


def _slip_estimate() -> SlipEstimate:
    msg = SlipEstimate(source=SlipEstimate.SOURCE_WHEEL_WALKING_STEP, valid=True, reason="",
                       routine=False, note="short step", sigma=0.31, sigma_std=0.04,
                       sigma_eq20=0.42, rho=math.nan, rho_std=math.nan, slope_deg=-3.5,
                       slope_std_deg=0.2, turn_radius_m=math.inf,
                       turn_radius_measured_m=120.0, speed_factor=1.6, step_index=7,
                       step_start_s=20.0, step_end_s=22.5, d_min_m=0.01, d_max_m=0.09,
                       d_w_m=0.05, stepping_side="left", corrected=True)
    msg.header.stamp.sec = 22
    return msg


def _mode_decision() -> ModeDecision:
    return ModeDecision(mode="wheel_walking", switched=True, active_mode="normal_driving",
                        request_step=False, reason="WW cheaper by 12 A s/m", has_lookup=True,
                        sigma=0.55, slope_deg=8.0, terrain_coord=2.4, saturated=False,
                        nearest_terrain=2, nearest_slope_deg=10.0, av_nd_as_per_m=math.inf,
                        av_ww_as_per_m=88.0, blm_as_per_m=-math.inf)


def _motor_currents() -> MotorCurrents:
    return MotorCurrents(name=["fl_wheel_joint", "fr_wheel_joint"], current_a=[0.5, 0.75],
                         charge_as=[10.0, 12.5], total_current_a=1.25, total_charge_as=22.5)


def _slip_truth() -> SlipTruth:
    msg = SlipTruth(terrain_id=5, slope_deg=6.0, body_speed_mps=0.021, wheel_speed_mps=0.08,
                    legs_walking=False, sigma=0.7375, sigma_steady=math.nan)
    msg.header.stamp.sec = 30
    return msg


def _estimator_tick() -> EstimatorTick:
    from nav_msgs.msg import Odometry

    vo = Odometry(child_frame_id="base_link")
    vo.header.stamp.sec, vo.header.frame_id = 29, "odom"
    vo.pose.pose.position.x = 1.25
    msg = EstimatorTick(active_mode="normal_driving", estimates=[_slip_estimate()],
                        visual_odometry=[vo])
    msg.header.stamp.sec = 30
    return msg


def _mode_command() -> ModeCommand:
    msg = ModeCommand(mode=ModeCommand.WHEEL_WALKING, switched=True,
                      request_accelerated_step=False)
    msg.header.stamp.sec, msg.header.stamp.nanosec = 30, 20_000_000
    return msg


SAMPLES = {"WheelWalkingStep": _step, "GaitState": _gait_state, "SlipEstimate": _slip_estimate,
           "ModeDecision": _mode_decision, "MotorCurrents": _motor_currents,
           "SlipTruth": _slip_truth, "EstimatorTick": _estimator_tick,
           "ModeCommand": _mode_command}


def _same(a: object, b: object) -> bool:
    """Field-wise equality of two messages (NaN equals NaN)."""
    if hasattr(a, "get_fields_and_field_types"):
        return type(a) is type(b) and all(
            _same(getattr(a, f), getattr(b, f)) for f in a.get_fields_and_field_types())
    if isinstance(a, float) and isinstance(b, float) and math.isnan(a):
        return math.isnan(b)
    if isinstance(a, (list, tuple)) or (hasattr(a, "tolist") and getattr(a, "ndim", 0)):
        a_list, b_list = list(a), list(b)  # (an array; a numpy scalar, e.g. a covariance's
        # element, is compared as a number)
        return len(a_list) == len(b_list) and all(map(_same, a_list, b_list))
    return a == b


# -- the .msg files vs the generated classes ----------------------------------------------------
def test_the_package_has_exactly_the_eight_messages() -> None:
    assert sorted(p.stem for p in MSG_DIR.glob("*.msg")) == sorted(CLASSES)


@pytest.mark.parametrize("name", sorted(CLASSES))
def test_msg_file_matches_the_generated_class(name: str) -> None:
    fields, constants, comments = parse_msg(MSG_DIR / f"{name}.msg")
    assert list(fields) == EXPECTED_FIELDS[name]
    assert constants == EXPECTED_CONSTANTS.get(name, {})
    cls = CLASSES[name]
    assert cls.get_fields_and_field_types() == fields
    for const, value in constants.items():
        assert getattr(cls, const) == value
    assert not [f for f, c in comments.items() if not c and f != "header"], \
        f"{name}: fields without a comment"


def test_the_installed_msg_files_are_the_sources() -> None:
    # what the bag writer reads (share/exoter_msgs/msg under AMENT_PREFIX_PATH) is the source
    installed = REPO_ROOT / "ros_ws" / "install" / "exoter_msgs" / "share" / "exoter_msgs" / "msg"
    for src in MSG_DIR.glob("*.msg"):
        assert (installed / src.name).read_text(encoding="utf-8") == src.read_text("utf-8")


# -- CDR -------------------------------------------------------------------------------------
@pytest.mark.parametrize("name", sorted(CLASSES))
def test_serialize_deserialize_round_trip(name: str) -> None:
    msg = SAMPLES[name]()
    data = serialize_message(msg)
    back = deserialize_message(data, CLASSES[name])
    assert _same(back, msg)
    assert not _same(back, CLASSES[name]())  # the sample is not the default message


def test_defaults_are_plain_zeros() -> None:
    # the nodes must set the NaN / -1 "not applicable" values themselves
    est = SlipEstimate()
    assert est.sigma == 0.0 and est.step_index == 0 and est.source == ""
    assert GaitState().step.index == 0


# -- DDS ---------------------------------------------------------------------------------------
@pytest.mark.graph
@pytest.mark.timeout(60)
def test_slip_estimate_goes_from_one_context_to_another(ros_domain_id: int) -> None:
    topic = "/exoter_msgs_test/estimate"
    sent = _slip_estimate()
    received: list[SlipEstimate] = []
    with TestNode("exoter_msgs_pub", ros_domain_id) as pub_side, \
            TestNode("exoter_msgs_sub", ros_domain_id) as sub_side:
        pub = pub_side.node.create_publisher(SlipEstimate, topic, 10)
        sub_side.node.create_subscription(SlipEstimate, topic, received.append, 10)
        pub_side.spin_until(lambda: pub.get_subscription_count() > 0, 20.0,
                            "the publisher to match the subscriber")
        pub.publish(sent)
        sub_side.spin_until(lambda: received, 20.0, "the SlipEstimate")
        infos = sub_side.node.get_publishers_info_by_topic(topic)
    assert _same(received[0], sent)
    assert math.isnan(received[0].rho) and math.isinf(received[0].turn_radius_m)
    assert [i.topic_type for i in infos] == ["exoter_msgs/msg/SlipEstimate"]
    assert str(infos[0].topic_type_hash) == _ros_type_hash("SlipEstimate")


# -- bags --------------------------------------------------------------------------------------
def _ros_type_hash(name: str) -> str:
    """The RIHS01 hash rosidl computed for exoter_msgs/msg/NAME (its installed type description)."""
    path = (REPO_ROOT / "ros_ws" / "install" / "exoter_msgs" / "share" / "exoter_msgs" / "msg"
            / f"{name}.json")
    hashes = json.loads(path.read_text(encoding="utf-8"))["type_hashes"]
    return next(h["hash_string"] for h in hashes if h["type_name"] == f"exoter_msgs/msg/{name}")


def test_gait_state_full_definition_has_its_dependencies() -> None:
    encoding, text = full_definition("exoter_msgs/msg/GaitState")
    assert encoding == "ros2msg"
    own = (MSG_DIR / "GaitState.msg").read_text(encoding="utf-8")
    assert text.startswith(own)
    headers = [line for line in text.splitlines() if line.startswith("MSG: ")]
    assert headers == ["MSG: exoter_msgs/WheelWalkingStep", "MSG: std_msgs/Header",
                       "MSG: builtin_interfaces/Time"]
    assert text.count(DELIMITER) == len(headers)
    step = (MSG_DIR / "WheelWalkingStep.msg").read_text(encoding="utf-8")
    assert "\n" + DELIMITER + "MSG: exoter_msgs/WheelWalkingStep\n" + step in text


def test_rosbags_computes_the_same_type_hash_from_the_msg_files() -> None:
    store = get_typestore(Stores.ROS2_JAZZY)
    types = {}
    for name in ("WheelWalkingStep", "GaitState"):
        types.update(get_types_from_msg((MSG_DIR / f"{name}.msg").read_text("utf-8"),
                                        f"exoter_msgs/msg/{name}"))
    store.register(types)
    assert store.hash_rihs01("exoter_msgs/msg/GaitState") == _ros_type_hash("GaitState")


def test_bag_with_gait_states_reads_back_with_rosbags(tmp_path: Path) -> None:
    bag = tmp_path / "gait"
    topic, type_name = "/exoter_planner/gait_state", "exoter_msgs/msg/GaitState"
    writer = BagWriter(bag)
    writer.add_topic(topic, type_name, [qos_mod.make_profile(durability="transient_local")],
                     _ros_type_hash("GaitState"))
    sent = []
    for k in range(3):
        msg = _gait_state()
        msg.step.index = 5 + k
        msg.step_phase = 0.25 * k
        msg.header.stamp.sec = 14 + k
        sent.append(msg)
        writer.write(topic, serialize_message(msg), (14 + k) * 1_000_000_000)
    writer.close(custom_data={"exoter_time_source": "sim"})

    # no default typestore: rosbags takes the types from the bag's ros2msg schema
    with AnyReader([bag]) as reader:
        assert [(c.topic, c.msgtype) for c in reader.connections] == [(topic, type_name)]
        got = [(t, reader.deserialize(raw, c.msgtype)) for c, t, raw in reader.messages()]
    assert [t for t, _ in got] == [14_000_000_000, 15_000_000_000, 16_000_000_000]
    for (_, msg), ref in zip(got, sent, strict=True):
        assert msg.header.stamp.sec == ref.header.stamp.sec
        assert msg.header.frame_id == "base_link"
        assert msg.requested_mode == msg.active_mode == "wheel_walking"
        assert msg.gait_rate == pytest.approx(0.75) and msg.body_speed_mps == pytest.approx(0.02)
        assert msg.in_step and msg.has_last_step
        assert msg.step_phase == pytest.approx(ref.step_phase)
        for field in EXPECTED_FIELDS["WheelWalkingStep"]:
            assert getattr(msg.step, field) == pytest.approx(getattr(ref.step, field))
            assert getattr(msg.last_step, field) == pytest.approx(getattr(ref.last_step, field))
    # the constants come through the schema too
    assert got[0][1].WHEEL_WALKING == "wheel_walking"
