"""ExoTeR visualisation: markers of the path by mode, the Foxglove live bridge, and the video renderer of a recorded run."""
