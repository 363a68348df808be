"""exoter_foxglove_bridge: the graph's topics on a Foxglove WebSocket server (node.py, the
rclpy shell; server.py, the foxglove-sdk side, ROS-free; parameters.py)."""
