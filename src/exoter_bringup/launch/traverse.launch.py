"""The whole graph, as `exoter run` starts it (registry.NODES and registry.RECORDER): the
simulation and the planner (sim.launch.py, included), the slip estimator, the localization
filter, the mode selector, the path follower (on the sim's course) when ``follow_path`` is
true, the state publisher (the links on /tf), the path marker (the true path by mode, for
viewers) when ``markers`` is true, the Foxglove bridge (ws://127.0.0.1:8765) when
``foxglove`` is true, and the recorder when ``record`` is true.

    ros2 launch exoter_bringup traverse.launch.py [course:=demo] [sensor_profile:=ideal]
        [drive_model:=paper_eq8] [follow_path:=false] [markers:=false] [foxglove:=true]
        [namespace:=rover1]
        [use_sim_time:=true] [record:=true] [bag_dir:=out/bags/run1] [share_process:=false]

Each node reads its installed parameter file (share/<package>/config/<package>.yaml, keyed
``/**/<node>`` so it applies in any namespace) and, on top, the scenario runner's defaults
(registry NodeSpec.defaults): the simulation in lockstep and as fast as possible
(real_time_factor 0), the other nodes on the simulation's clock (the simulation is the clock,
so it gets no use_sim_time). The recorder gets only ``bag_dir``, as from the runner ('' = a
rosbag2_<date> folder in the working directory). /clock is remapped into the namespace, so two
rovers can share a ROS domain. The sim and the planner share a process unless
``share_process`` is false (sim.launch.py). Unlike `exoter run`, the processes start
together: the lockstep simulation holds t = 0 until the planner answers, but nothing waits
for DDS discovery, so the bag and the listeners may miss the first messages.
"""

import os

from ament_index_python.packages import get_package_share_directory
from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument, IncludeLaunchDescription
from launch.conditions import IfCondition
from launch.launch_description_sources import PythonLaunchDescriptionSource
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node
from launch_ros.parameter_descriptions import ParameterValue


def generate_launch_description() -> LaunchDescription:
    namespace = LaunchConfiguration("namespace")
    use_sim_time = ParameterValue(LaunchConfiguration("use_sim_time"), value_type=bool)
    clock_in_namespace = [("/clock", "clock")]  # relative: <namespace>/clock
    estimator_params = os.path.join(get_package_share_directory("exoter_slip_estimator"), "config",
                                    "exoter_slip_estimator.yaml")
    localization_params = os.path.join(get_package_share_directory("exoter_localization"),
                                       "config", "exoter_localization.yaml")
    selector_params = os.path.join(get_package_share_directory("exoter_mode_selector"), "config",
                                   "exoter_mode_selector.yaml")
    follower_params = os.path.join(get_package_share_directory("exoter_planner"), "config",
                                   "exoter_path_follower.yaml")
    marker_params = os.path.join(get_package_share_directory("exoter_viz"), "config",
                                 "exoter_path_marker.yaml")
    state_params = os.path.join(get_package_share_directory("exoter_viz"), "config",
                                "exoter_state_publisher.yaml")
    bridge_params = os.path.join(get_package_share_directory("exoter_viz"), "config",
                                 "exoter_foxglove_bridge.yaml")
    # in the runner's start order: the recorder, the listeners, the sim, the planner
    return LaunchDescription([
        DeclareLaunchArgument("course", default_value="demo",
                              description="the sim's course: a file or a name in "
                                          "config/courses ('' = one terrain and one slope)"),
        DeclareLaunchArgument("sensor_profile", default_value="",
                              description="the sim's sensor models: a profile of "
                                          "config/sensors.yaml (ideal, realistic; '' = the "
                                          "file's default)"),
        DeclareLaunchArgument("drive_model", default_value="",
                              description="the sim's joint drive model (physical, paper_eq8, "
                                          "lossless_gear; '' = config/rover.yaml's)"),
        DeclareLaunchArgument("namespace", default_value="",
                              description="namespace of every node ('' = none)"),
        DeclareLaunchArgument("use_sim_time", default_value="true",
                              description="the nodes but the sim run on its /clock"),
        DeclareLaunchArgument("follow_path", default_value="true",
                              description="also start the path follower on the course "
                                          "(exoter_path_follower: it commands /cmd_vel)"),
        DeclareLaunchArgument("markers", default_value="true",
                              description="also start the path marker (exoter_path_marker: "
                                          "the true path by mode, for viewers)"),
        DeclareLaunchArgument("foxglove", default_value="false",
                              description="also start the Foxglove bridge "
                                          "(exoter_foxglove_bridge, ws://127.0.0.1:8765)"),
        DeclareLaunchArgument("record", default_value="false",
                              description="also start the recorder (exoter_bag)"),
        DeclareLaunchArgument("share_process", default_value="true",
                              description="the sim and the planner in one process "
                                          "(exoter_node_container), as `exoter run` starts "
                                          "them by default; false: a process each"),
        DeclareLaunchArgument("bag_dir", default_value="",
                              description="the recorder's bag folder ('' = rosbag2_<date>)"),
        Node(
            package="exoter_bag", executable="exoter_recorder", name="exoter_recorder",
            namespace=namespace, output="screen",
            condition=IfCondition(LaunchConfiguration("record")),
            parameters=[{
                "bag_dir": ParameterValue(LaunchConfiguration("bag_dir"), value_type=str),
            }],
            remappings=clock_in_namespace,
        ),
        Node(
            package="exoter_slip_estimator", executable="exoter_slip_estimator",
            name="exoter_slip_estimator",
            namespace=namespace, output="screen",
            parameters=[estimator_params, {"use_sim_time": use_sim_time}],
            remappings=clock_in_namespace,
        ),
        Node(
            package="exoter_localization", executable="exoter_localization",
            name="exoter_localization",
            namespace=namespace, output="screen",
            parameters=[localization_params, {"use_sim_time": use_sim_time}],
            remappings=clock_in_namespace,
        ),
        Node(
            package="exoter_mode_selector", executable="exoter_mode_selector",
            name="exoter_mode_selector",
            namespace=namespace, output="screen",
            # it answers every tick the estimator took (lockstep, as `exoter run` sets it)
            parameters=[selector_params, {"use_sim_time": use_sim_time, "lockstep": True}],
            remappings=clock_in_namespace,
        ),
        Node(
            package="exoter_planner", executable="exoter_path_follower",
            name="exoter_path_follower",
            namespace=namespace, output="screen",
            condition=IfCondition(LaunchConfiguration("follow_path")),
            parameters=[follower_params, {
                "use_sim_time": use_sim_time,
                "course": ParameterValue(LaunchConfiguration("course"), value_type=str),
            }],
            remappings=clock_in_namespace,
        ),
        Node(
            package="exoter_viz", executable="exoter_path_marker", name="exoter_path_marker",
            namespace=namespace, output="screen",
            condition=IfCondition(LaunchConfiguration("markers")),
            parameters=[marker_params, {"use_sim_time": use_sim_time}],
            remappings=clock_in_namespace,
        ),
        Node(
            package="exoter_viz", executable="exoter_state_publisher",
            name="exoter_state_publisher",
            namespace=namespace, output="screen",
            parameters=[state_params, {"use_sim_time": use_sim_time}],
            remappings=clock_in_namespace,
        ),
        Node(
            package="exoter_viz", executable="exoter_foxglove_bridge",
            name="exoter_foxglove_bridge",
            namespace=namespace, output="screen",
            condition=IfCondition(LaunchConfiguration("foxglove")),
            parameters=[bridge_params, {"use_sim_time": use_sim_time}],
            remappings=clock_in_namespace,
        ),
        # the simulation and the planner, last (the runner's order): sim.launch.py, which
        # starts them alone, with this file's arguments
        IncludeLaunchDescription(
            PythonLaunchDescriptionSource(os.path.join(
                get_package_share_directory("exoter_bringup"), "launch", "sim.launch.py")),
            launch_arguments={
                "course": LaunchConfiguration("course"),
                "sensor_profile": LaunchConfiguration("sensor_profile"),
                "drive_model": LaunchConfiguration("drive_model"),
                "namespace": LaunchConfiguration("namespace"),
                "use_sim_time": LaunchConfiguration("use_sim_time"),
                # the follower commands every tick: the planner waits for it (lockstep)
                "wait_for_cmd_vel": LaunchConfiguration("follow_path"),
                # and for the mode selector's answer to the tick before
                "wait_for_mode_command": "true",
                "share_process": LaunchConfiguration("share_process"),
            }.items(),
        ),
    ])
