"""Recording, inspecting and replaying rosbag2-style MCAP bags of the ExoTeR graph, split as
rosbag2 is:

* :mod:`.storage`: the bag format, ROS-free (a folder with ``metadata.yaml`` and one
  ``.mcap``): writer, MCAP writer and scanner, reader, metadata, message definitions for the
  ``ros2msg`` schemas, QoS profiles, the log clock;
* :mod:`.transport`: the nodes, ``exoter_recorder`` (:mod:`.transport.recorder`) and
  ``exoter_replay`` (:mod:`.transport.replay`, also what ``exoter replay`` runs), with their
  parameters;
* :mod:`.info` and :mod:`.recover`: what ``exoter info`` and ``exoter bag recover`` call.

Starting the recorder as a process and waiting for it is the orchestration's
(``exoter_bringup.recorder_process``).
"""
