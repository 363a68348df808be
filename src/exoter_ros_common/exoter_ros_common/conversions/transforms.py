"""``tf2_msgs/TFMessage`` on ``tf`` and ``tf_static`` from exoter_core's transforms: the URDF's
joints (:class:`~exoter_core.urdf_kinematics.JointTransform`, the state publisher) and planar
poses (odom -> base_link from the localization filter, the ground truth's frame from the
simulation). Each transform is stamped with the tick it belongs to."""

from __future__ import annotations

from collections.abc import Sequence

from builtin_interfaces.msg import Time
from geometry_msgs.msg import TransformStamped

from exoter_core.urdf_kinematics import JointTransform
from tf2_msgs.msg import TFMessage

Vector = tuple[float, float, float]
Quaternion = tuple[float, float, float, float]


def transform_msg(stamp: Time, parent: str, child: str, translation: Vector,
                  rotation: Quaternion) -> TransformStamped:
    """parent -> child at ``stamp`` (rotation x, y, z, w)."""
    msg = TransformStamped()
    msg.header.stamp = stamp
    msg.header.frame_id = parent
    msg.child_frame_id = child
    t, r = msg.transform.translation, msg.transform.rotation
    t.x, t.y, t.z = (float(v) for v in translation)
    r.x, r.y, r.z, r.w = (float(v) for v in rotation)
    return msg


def joint_transforms_msg(stamp: Time, transforms: Sequence[JointTransform],
                         frame_prefix: str = "") -> TFMessage:
    """The joints' transforms in one message (``frame_prefix`` before every frame name, as
    robot_state_publisher's parameter of that name)."""
    return TFMessage(transforms=[
        transform_msg(stamp, frame_prefix + t.parent, frame_prefix + t.child, t.translation,
                      t.rotation) for t in transforms])
