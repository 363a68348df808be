"""The simulation and the planner, as `exoter run` starts them (registry.NODES).

    ros2 launch exoter_bringup sim.launch.py [course:=demo] [sensor_profile:=ideal]
        [drive_model:=paper_eq8]
        [namespace:=rover1]
        [use_sim_time:=true] [wait_for_cmd_vel:=true] [wait_for_mode_command:=true]
        [share_process:=false]

Each node reads its installed parameter file (share/<package>/config/<package>.yaml, keyed
``/**/<node>`` so it applies in any namespace) and, on top, the scenario runner's defaults
(registry NodeSpec.defaults): the simulation in lockstep (it advances a control period only
once the planner answered) and as fast as possible (real_time_factor 0); the planner on the
simulation's clock. The simulation is the clock, so it gets no use_sim_time of its own. /clock is
remapped into the namespace, so two rovers can share a ROS domain. With ``share_process``
(the default, as `exoter run`) both run in one process, exoter_node_container, each a node of
its own. Unlike `exoter run`, the nodes start together (the lockstep simulation holds t = 0
until the planner answers; it is not started paused, as nothing here would unpause it).
"""

import os

from ament_index_python.packages import get_package_share_directory
from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument
from launch.conditions import IfCondition, UnlessCondition
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node
from launch_ros.parameter_descriptions import ParameterValue


def generate_launch_description() -> LaunchDescription:
    namespace = LaunchConfiguration("namespace")
    use_sim_time = ParameterValue(LaunchConfiguration("use_sim_time"), value_type=bool)
    clock_in_namespace = [("/clock", "clock")]  # relative: <namespace>/clock
    sim_params = os.path.join(get_package_share_directory("exoter_sim_node"), "config",
                              "exoter_sim_node.yaml")
    planner_params = os.path.join(get_package_share_directory("exoter_planner"), "config",
                                  "exoter_planner.yaml")
    sim_overrides = {
        "lockstep": True,
        "real_time_factor": 0.0,
        "course": ParameterValue(LaunchConfiguration("course"), value_type=str),
        "sensor_profile": ParameterValue(LaunchConfiguration("sensor_profile"), value_type=str),
        "drive_model": ParameterValue(LaunchConfiguration("drive_model"), value_type=str),
    }
    planner_overrides = {
        "use_sim_time": use_sim_time,
        "wait_for_cmd_vel": ParameterValue(LaunchConfiguration("wait_for_cmd_vel"),
                                           value_type=bool),
        "wait_for_mode_command": ParameterValue(LaunchConfiguration("wait_for_mode_command"),
                                                value_type=bool),
    }
    return LaunchDescription([
        DeclareLaunchArgument("course", default_value="",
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
        DeclareLaunchArgument("wait_for_cmd_vel", default_value="false",
                              description="the planner answers each tick once the /cmd_vel "
                                          "stamped with it came (a per-tick commander: the "
                                          "path follower)"),
        DeclareLaunchArgument("wait_for_mode_command", default_value="false",
                              description="the planner takes the mode from the mode "
                                          "selector's answer to each tick and waits for it "
                                          "(the selector with lockstep)"),
        DeclareLaunchArgument("share_process", default_value="true",
                              description="the sim and the planner in one process "
                                          "(exoter_node_container, as `exoter run` starts "
                                          "them by default); false: a process each"),
        Node(
            package="exoter_sim_node", executable="exoter_sim_node", name="exoter_sim_node",
            namespace=namespace, output="screen",
            condition=UnlessCondition(LaunchConfiguration("share_process")),
            parameters=[sim_params, sim_overrides],
            remappings=clock_in_namespace,
        ),
        Node(
            package="exoter_planner", executable="exoter_planner", name="exoter_planner",
            namespace=namespace, output="screen",
            condition=UnlessCondition(LaunchConfiguration("share_process")),
            parameters=[planner_params, planner_overrides],
            remappings=clock_in_namespace,
        ),
        # both in one process, each under its own name (no `name` here: it would rename
        # both); a parameter dict reaches every node of the process, so the sim also gets
        # the planner's use_sim_time, which changes nothing on it (it is the clock: its loop
        # runs on the wall clock)
        Node(
            package="exoter_bringup", executable="exoter_node_container",
            namespace=namespace, output="screen",
            condition=IfCondition(LaunchConfiguration("share_process")),
            arguments=["exoter_sim_node", "exoter_planner"],
            parameters=[sim_params, planner_params, {**sim_overrides, **planner_overrides}],
            remappings=clock_in_namespace,
        ),
    ])
