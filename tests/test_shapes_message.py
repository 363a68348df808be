"""The rover markers' reused message (exoter_ros_common.conversions.markers.ShapesMessage)
is the message shapes_msg builds, call after call."""

from __future__ import annotations

from exoter_core.world.scene import Shape
from exoter_ros_common.conversions.markers import ShapesMessage, shapes_msg


def _shapes(x: float, n: int) -> list[Shape]:
    out = [Shape(f"link/{k}", "box" if k % 2 else "cylinder", (x + k, 0.5 * k, 0.1),
                 (0.0, 0.0, 0.0, 1.0), (0.1, 0.2, 0.3), (0.2, 0.4, 0.6, 1.0))
           for k in range(n)]
    return [*out, Shape("label", "text", (x, 0.0, 0.5), (0.0, 0.0, 0.0, 1.0), (0.0, 0.0, 0.1),
                        (1.0, 1.0, 1.0, 1.0), "ExoTeR")]


def test_each_call_gives_the_message_shapes_msg_builds() -> None:
    reused = ShapesMessage("rover")
    for t, (x, n) in enumerate([(0.0, 5), (1.5, 5), (2.0, 3), (3.0, 6)]):
        shapes = _shapes(x, n)
        # equal messages (rosidl's == compares every field, nested ones too; the CDR bytes
        # may differ in their alignment padding)
        assert reused(shapes, 0.1 * t) == shapes_msg(shapes, "rover", 0.1 * t), t
    msg = reused(_shapes(0.0, 1), 1.0)
    assert [m.id for m in msg.markers] == [0, 1]
    assert [m.ns for m in msg.markers] == ["rover", "rover_labels"]
