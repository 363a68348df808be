# Parameters of exoter_foxglove_bridge (exoter_viz): the graph's topics on a Foxglove
# WebSocket server (ws://HOST:PORT), as foxglove_bridge serves them.
/**/exoter_foxglove_bridge:
  ros__parameters:
    # the address the server listens on (127.0.0.1: this machine only)
    host: 127.0.0.1
    # the server's TCP port, in [1, 65535]; the Foxglove app connects to ws://localhost:PORT
    port: 8765
    # wall seconds between graph scans for topics that appeared or went, in [0.05, 60]
    scan_period_s: 0.5
    # KEEP_LAST depth of each topic's subscription, in [1, 100000]
    queue_depth: 100
