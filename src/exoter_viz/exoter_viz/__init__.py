"""ExoTeR visualisation: the path by mode as markers, the Foxglove live bridge, and the
video renderer of a recorded run."""
