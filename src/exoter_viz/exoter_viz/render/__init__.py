"""The headless renderer behind ``exoter render``: a video of a recorded run from its bag.

What Foxglove's 3D panel shows of the run, drawn from the markers the simulation publishes
(``ground_truth/rover_markers``, ``ground_truth/course_markers``,
``ground_truth/path_markers``) and seen by a chase camera that follows the true pose
(``ground_truth/odom``), with an overlay of the simulated time, the active locomotion mode,
the latest valid slip estimate and the total drive current, and a top view of the path.

Modules: :mod:`.markers` (marker semantics), :mod:`.camera`, :mod:`.solids` (pybullet
TinyRenderer), :mod:`.painter` (PIL: ground, lines, labels), :mod:`.overlay`, :mod:`.frame`
(one frame), :mod:`.playback` (the bag, decoded with rclpy's serialization: no node, no DDS),
:mod:`.video` (:func:`render_run`). Everything but :mod:`.playback` is ROS-free.
"""

from exoter_viz.render.playback import RunError
from exoter_viz.render.video import RenderOptions, RenderResult, render_run

__all__ = ["RenderOptions", "RenderResult", "RunError", "render_run"]
