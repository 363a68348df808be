# Parameters of exoter_foxglove_bridge (exoter_viz): the graph's topics on a Foxglove
# WebSocket server (ws://HOST:PORT), as foxglove_bridge serves them.
exoter_foxglove_bridge:
  ros__parameters:
    host: 127.0.0.1
    port: 8765
