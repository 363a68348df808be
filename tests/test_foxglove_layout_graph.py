"""The shipped Foxglove layout (config/foxglove/exoter.json) against a recorded run (issue 15).

A short closed-loop run (sim, planner, slip estimator, mode selector, path marker; every node
its own process over DDS, recorded) gives a bag. Each message path the layout's Plot and
State Transitions panels use is resolved as Foxglove resolves it (``/topic.field.field``, on
the messages decoded from the bag's own ros2msg schemas with the independent `rosbags`
reader): a Plot path must give numbers, finite ones among them, a State Transitions path
strings, and every topic of the 3D panel must hold markers or poses; its robot model (the URDF
layer, from /robot_description) is placed by /tf: odom -> base_link from the localization
filter, every link of the description from the state publisher, and the ground truth as a
frame of its own. The Foxglove app itself is not run here (no display, no network): this checks
what it would read.
"""

from __future__ import annotations

import json
import math
import re
from pathlib import Path
from typing import Any

import pytest
import yaml
from ros_helpers import REPO_ROOT, bag_typestore

from exoter_bringup.orchestration import load_scenario, run_scenario

pytestmark = pytest.mark.graph

LAYOUT = REPO_ROOT / "config" / "foxglove" / "exoter.json"
PATH = re.compile(r"^(/[A-Za-z0-9_/]+)\.([A-Za-z0-9_.]+)$")

SCENARIO = {
    "name": "foxglove_layout",
    "description": "terrain 4, the selector's closed loop, for the layout test",
    "duration_s": 14.0,
    "record": True,
    "nodes": {
        "exoter_sim_node": {"terrain": 4},
        "exoter_planner": {"initial_mode": "normal_driving"},
        "exoter_slip_estimator": {},
        "exoter_mode_selector": {"initial_mode": "normal_driving"},
        "exoter_path_marker": {},
        "exoter_localization": {},
        "exoter_state_publisher": {},
    },
}


def _layout() -> dict[str, Any]:
    return json.loads(LAYOUT.read_text())


def _leaves(node: Any) -> list[str]:
    if isinstance(node, str):
        return [node]
    return _leaves(node["first"]) + _leaves(node["second"])


def test_the_layout_is_a_complete_mosaic() -> None:
    layout = _layout()
    leaves = _leaves(layout["layout"])
    assert len(leaves) == len(set(leaves)) and set(leaves) == set(layout["configById"])
    kinds = {panel.split("!")[0] for panel in leaves}
    assert kinds == {"3D", "Plot", "StateTransitions", "DiagnosticSummary"}
    for key in ("globalVariables", "userNodes", "playbackConfig"):
        assert key in layout


@pytest.fixture(scope="module")
def run_bag(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The bag of a short run."""
    folder = tmp_path_factory.mktemp("layout")
    path = folder / "scenario.yaml"
    path.write_text(yaml.safe_dump(SCENARIO))
    result = run_scenario(load_scenario(path), folder / "run")
    assert result.ok, result
    return folder / "run" / "bag"


@pytest.fixture(scope="module")
def recorded(run_bag: Path) -> dict[str, list[Any]]:
    """topic -> its decoded messages, from the bag of a short run."""
    from rosbags.rosbag2 import Reader

    messages: dict[str, list[Any]] = {}
    with Reader(run_bag) as reader:
        typestore = bag_typestore(reader)
        for conn, _t, raw in reader.messages():
            messages.setdefault(conn.topic, []).append(
                typestore.deserialize_cdr(raw, conn.msgtype))
    return messages


def test_foxgloves_decoder_reads_every_topic_of_the_bag(run_bag: Path, recorded) -> None:
    """mcap_ros2's decoder (the one Foxglove's ros2msg support is built on) decodes a message
    of every topic from the bag's own schemas, the lockstep links (the estimator's ticks,
    the selector's commands) and the diagnostics among them."""
    from mcap.reader import make_reader
    from mcap_ros2.decoder import DecoderFactory

    decoded: dict[str, Any] = {}
    with open(next(run_bag.glob("*.mcap")), "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        for _schema, channel, _message, msg in reader.iter_decoded_messages():
            decoded.setdefault(channel.topic, msg)
    assert set(decoded) == set(recorded)
    tick = decoded["/exoter_slip_estimator/tick"]
    assert tick.active_mode == "normal_driving"
    assert decoded["/exoter_mode_selector/command"].mode == "normal_driving"
    with_estimates = [m for m in recorded["/exoter_slip_estimator/tick"] if m.estimates]
    assert with_estimates and with_estimates[0].visual_odometry  # an ND estimate per update


def _values(messages: dict[str, list[Any]], path: str) -> list[Any]:
    m = PATH.match(path)
    assert m, f"not a /topic.field path: {path}"
    topic, fields = m.group(1), m.group(2).split(".")
    assert messages.get(topic), f"{path}: no messages on {topic}"
    out = []
    for msg in messages[topic]:
        value = msg
        for f in fields:
            assert hasattr(value, f), f"{path}: {type(value).__name__} has no field {f!r}"
            value = getattr(value, f)
        out.append(value)
    return out


def test_every_plotted_path_gives_numbers(recorded) -> None:
    panels = _layout()["configById"]
    plotted = [p["value"] for key, cfg in panels.items() if key.startswith("Plot!")
               for p in cfg["paths"]]
    # what the issue asks to plot: slip estimated and true, rolling resistance, slope,
    # total current, the BLM margin
    for wanted in ("/exoter_slip_estimator/estimate.sigma", "/ground_truth/slip.sigma_steady",
                   "/exoter_slip_estimator/estimate.rho",
                   "/exoter_slip_estimator/estimate.slope_deg",
                   "/motor_currents.total_current_a",
                   "/exoter_mode_selector/decision.blm_as_per_m"):
        assert wanted in plotted
    for path in plotted:
        values = _values(recorded, path)
        assert all(isinstance(v, int | float) and not isinstance(v, bool) for v in values), path
        finite = [v for v in values if math.isfinite(v)]
        assert finite, f"{path}: no finite value in {len(values)} messages"


def test_the_true_and_estimated_slip_agree_roughly(recorded) -> None:
    """On terrain 4 flat in ND the estimates and the steady true slip (Table 4: 0.48) meet."""
    est = [v for v in _values(recorded, "/exoter_slip_estimator/estimate.sigma")
           if math.isfinite(v)]
    steady = set(_values(recorded, "/ground_truth/slip.sigma_steady"))
    assert len(steady) == 1 and 0.4 < steady.pop() < 0.56
    assert 0.25 < est[-1] < 0.75


def test_the_state_transitions_are_strings(recorded) -> None:
    panels = _layout()["configById"]
    for key, cfg in panels.items():
        if key.startswith("StateTransitions!"):
            for p in cfg["paths"]:
                values = _values(recorded, p["value"])
                assert all(isinstance(v, str) for v in values)
                assert set(values) <= {"normal_driving", "wheel_walking", "stop"}


def test_the_3d_topics_hold_markers(recorded) -> None:
    topics = _layout()["configById"]["3D!exoter"]["topics"]
    for topic, settings in topics.items():
        assert recorded.get(topic), f"no messages on {topic}"
        if settings["visible"]:
            first = recorded[topic][0]
            assert hasattr(first, "markers"), topic
            assert all(m.header.frame_id == "odom" for m in first.markers if m.action == 0)


def test_the_readme_says_how_to_open_a_bag_with_it() -> None:
    readme = (REPO_ROOT / "README.md").read_text()
    assert "config/foxglove/exoter.json" in readme


def test_no_path_names_a_topic_the_graph_lacks() -> None:
    """Every topic of the layout is a name of exoter_ros_common.topics (root namespace)."""
    from exoter_ros_common import topics

    names = {topics.absolute(v) for k, v in vars(topics).items()
             if k.isupper() and isinstance(v, str)}
    text = json.dumps(_layout()["configById"])
    used = set(re.findall(r'"(/[a-z_/]+?)(?:\.[a-z_.]+)?"', text))
    used = {u for u in used if not u.startswith(("/move_base", "/clicked", "/initialpose"))}
    assert used <= names, sorted(used - names)


def test_the_robot_model_is_placed_by_the_transforms(recorded) -> None:
    """The URDF layer's description, and on /tf a transform for every one of its links at
    each joint state (stamped with it), odom -> base_link (the estimate: equal to
    /odometry/filtered) and odom -> ground_truth/base_link (equal to /ground_truth/odom)."""
    from exoter_core.urdf_kinematics import parse_joints

    layer = _layout()["configById"]["3D!exoter"]["layers"]["robot"]
    assert (layer["layerId"], layer["sourceType"]) == ("foxglove.Urdf", "topic")
    (description,) = recorded[layer["topic"]]
    joints = parse_joints(description.data)
    children = {j.child for j in joints}
    by_parent: dict[tuple[str, str], dict[int, Any]] = {}
    for msg in recorded["/tf"]:
        for t in msg.transforms:
            stamp = t.header.stamp.sec * 1_000_000_000 + t.header.stamp.nanosec
            by_parent.setdefault((t.header.frame_id, t.child_frame_id), {})[stamp] = t
    links = {child for (_parent, child) in by_parent}
    assert children <= links, sorted(children - links)
    states = {m.header.stamp.sec * 1_000_000_000 + m.header.stamp.nanosec
              for m in recorded["/joint_states"]}
    wheel = next(iter(k for k in by_parent if k[1] == "fl_wheel"))
    assert set(by_parent[wheel]) == states  # one per joint state, stamped with it

    def same(transforms: dict[int, Any], poses: list[Any]) -> int:
        n = 0
        for odom in poses:
            stamp = odom.header.stamp.sec * 1_000_000_000 + odom.header.stamp.nanosec
            t = transforms.get(stamp)
            if t is None:
                continue
            p, q = odom.pose.pose.position, odom.pose.pose.orientation
            tr, rot = t.transform.translation, t.transform.rotation
            assert (tr.x, tr.y, tr.z, rot.z, rot.w) == pytest.approx(
                (p.x, p.y, p.z, q.z, q.w), abs=1e-12)
            n += 1
        return n

    estimate = by_parent[("odom", "base_link")]
    assert same(estimate, recorded["/odometry/filtered"]) >= len(estimate) - 2 > 100
    truth = by_parent[("odom", "ground_truth/base_link")]
    assert same(truth, recorded["/ground_truth/odom"]) >= len(truth) - 2 > 100


def test_the_diagnostics_panel_shows_every_node(recorded) -> None:
    """The summary panel's topic holds a DiagnosticArray from every node of the run."""
    cfg = _layout()["configById"]["DiagnosticSummary!health"]
    names = {st.name.split(":")[0] for msg in recorded[cfg["topicToRender"]]
             for st in msg.status}
    assert names == set(SCENARIO["nodes"])
