"""tf2_msgs (issue 26): the stand-in interface package (src/tf2_msgs, built by `make setup`
where no tf2_msgs is installed) has the real package's definitions: the RIHS01 type hashes
rosidl computed for its messages are those of ROS 2 Jazzy's tf2_msgs, as the Jazzy type
store of the independent `rosbags` library computes them from the real definitions. Equal
hashes mean a real tf2 listener, RViz or Foxglove take our /tf as theirs."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from rosbags.typesys import Stores, get_typestore

REPO_ROOT = Path(__file__).resolve().parents[1]
INSTALLED = REPO_ROOT / "ros_ws" / "install" / "tf2_msgs" / "share" / "tf2_msgs" / "msg"
MESSAGES = ("TFMessage", "TF2Error")


def _rosidl_hash(name: str) -> str:
    hashes = json.loads((INSTALLED / f"{name}.json").read_text())["type_hashes"]
    (own,) = [h["hash_string"] for h in hashes if h["type_name"] == f"tf2_msgs/msg/{name}"]
    return own


@pytest.mark.skipif(not INSTALLED.is_dir(), reason="no ros_ws/install/tf2_msgs: run 'make "
                    "setup' (or a real tf2_msgs is installed and was used)")
@pytest.mark.parametrize("name", MESSAGES)
def test_the_type_hashes_are_jazzys(name: str) -> None:
    jazzy = get_typestore(Stores.ROS2_JAZZY)
    assert _rosidl_hash(name) == jazzy.hash_rihs01(f"tf2_msgs/msg/{name}")


def test_the_messages_import_and_serialize() -> None:
    from geometry_msgs.msg import TransformStamped
    from rclpy.serialization import deserialize_message, serialize_message

    from tf2_msgs.msg import TF2Error, TFMessage

    t = TransformStamped()
    t.header.frame_id, t.child_frame_id = "odom", "base_link"
    t.transform.translation.x = 1.5
    back = deserialize_message(serialize_message(TFMessage(transforms=[t])), TFMessage)
    assert back.transforms[0].child_frame_id == "base_link"
    assert back.transforms[0].transform.translation.x == 1.5
    assert TF2Error.TIMEOUT_ERROR == 5
