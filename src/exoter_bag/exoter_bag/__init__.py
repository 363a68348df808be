"""Recording, inspecting and replaying rosbag2-style MCAP bags of the ExoTeR graph.

* the bag format, ROS-free (a folder with ``metadata.yaml`` and one ``.mcap``):
  :mod:`.writer`, :mod:`.mcap_writer`, :mod:`.mcap_scan`, :mod:`.metadata`, :mod:`.msgdefs`,
  :mod:`.qos`;
* :mod:`.recorder_node`: the ``exoter_recorder`` node (console script), with
  :mod:`.recorder_settings`, :mod:`.logclock` and :mod:`.ros_io`; :mod:`.launch` starts it as
  a process and waits for it;
* :mod:`.reader`, :mod:`.info`, :mod:`.replay`, :mod:`.recover`: ``exoter info``,
  ``exoter replay``, ``exoter bag recover``; :mod:`.bench_record`: ``exoter bench record``.
"""
