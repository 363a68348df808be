"""The colours of the terrains and of the locomotion modes, shared by the figures, the 3D
markers (Foxglove, RViz), the Foxglove layout and the rendered videos (ROS-free).

Hex strings for matplotlib; :func:`rgba` gives the 0-1 floats a ``std_msgs/ColorRGBA`` and
pybullet take.
"""

from __future__ import annotations

# the terrains, from hard (1, light grey) to loose (6, dark sand): the paper's order
TERRAIN_COLOURS = {1: "#eeeeee", 2: "#e3dccf", 3: "#d9ccb0", 4: "#cfbb91", 5: "#c4aa73",
                   6: "#b99955"}
UNKNOWN_TERRAIN_COLOUR = "#dddddd"
# matplotlib's tab:orange, tab:blue and tab:red
MODE_COLOURS = {"normal_driving": "#ff7f0e", "wheel_walking": "#1f77b4", "stop": "#d62728"}
MODE_SHORT = {"normal_driving": "ND", "wheel_walking": "WW", "stop": "stop"}
UNKNOWN_MODE_COLOUR = "#7f7f7f"  # tab:gray: no mode heard yet
# the rover's links (rover_model.link_visuals): a gold chassis, grey legs, black wheels
CHASSIS_COLOUR = "#e8b00f"
LEG_COLOUR = "#8c8c8c"
WHEEL_COLOUR = "#262626"


def rgba(hex_colour: str, alpha: float = 1.0) -> tuple[float, float, float, float]:
    """``#rrggbb`` as (r, g, b, a) floats in [0, 1]."""
    h = hex_colour.lstrip("#")
    if len(h) != 6:
        raise ValueError(f"not a #rrggbb colour: {hex_colour!r}")
    return (int(h[0:2], 16) / 255.0, int(h[2:4], 16) / 255.0, int(h[4:6], 16) / 255.0,
            float(alpha))


def rgb255(hex_colour: str) -> tuple[int, int, int]:
    """``#rrggbb`` as 0-255 integers (images)."""
    r, g, b, _a = rgba(hex_colour)
    return (round(r * 255), round(g * 255), round(b * 255))


def terrain_colour(terrain_id: int) -> str:
    return TERRAIN_COLOURS.get(int(terrain_id), UNKNOWN_TERRAIN_COLOUR)


def mode_colour(mode: str | None) -> str:
    return MODE_COLOURS.get(mode or "", UNKNOWN_MODE_COLOUR)
