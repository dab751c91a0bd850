"""ROS 2 launch of the exo_gait graph (for real ROS installs; `exo-gait up` does the same without
launch). ros2 launch exo_gait exo_gait.launch.py condition:=healthy policy:=zero mode:=lockstep
record:=true bag:=bags/recording

autostart:=false leaves assist_policy (a lifecycle node) unconfigured for an operator
(`ros2 lifecycle set /assist_policy configure`, then `activate`), as `exo-gait up --inactive`;
the simulator then does not wait for its commands. on_fall:=reset restarts a fallen walk.
realtime_priority:=50 runs the simulator (in realtime mode) and the reflex controller under
SCHED_FIFO, as `exo-gait up --mode realtime` does, where the system permits it."""
import os

from ament_index_python.packages import get_package_share_directory
from launch.actions import DeclareLaunchArgument
from launch.conditions import IfCondition
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node

from launch import LaunchDescription


def generate_launch_description():
    params = os.path.join(get_package_share_directory("exo_gait"), "params", "nodes.yaml")
    condition = LaunchConfiguration("condition")
    args = [
        DeclareLaunchArgument("condition", default_value="healthy"),
        DeclareLaunchArgument("policy", default_value="zero"),
        DeclareLaunchArgument("mode", default_value="lockstep"),
        DeclareLaunchArgument("duration", default_value="0.0"),
        DeclareLaunchArgument("record", default_value="false"),
        DeclareLaunchArgument("bag", default_value="bags/recording"),
        DeclareLaunchArgument("reference_bag", default_value=""),  # "": the default physics' healthy bag
        DeclareLaunchArgument("autostart", default_value="true"),
        DeclareLaunchArgument("on_fall", default_value="stop"),
        DeclareLaunchArgument("realtime_priority", default_value="0"),
    ]
    priority = {"realtime_priority": LaunchConfiguration("realtime_priority")}
    nodes = [
        Node(package="exo_gait", executable="reflex_controller", parameters=[params, {"condition": condition, **priority}]),
        Node(package="exo_gait", executable="assist_policy",
             parameters=[params, {"policy": LaunchConfiguration("policy"), "use_sim_time": True,
                                  "autostart": LaunchConfiguration("autostart")}]),
        Node(package="exo_gait", executable="dtw_evaluator",
             parameters=[params, {"reference_bag": LaunchConfiguration("reference_bag"), "use_sim_time": True}]),
        Node(package="exo_gait", executable="bag_recorder", condition=IfCondition(LaunchConfiguration("record")),
             parameters=[params, {"output": LaunchConfiguration("bag")}]),
        Node(package="exo_gait", executable="simulator",
             parameters=[params, {"condition": condition, "mode": LaunchConfiguration("mode"),
                                  "duration": LaunchConfiguration("duration"), "on_fall": LaunchConfiguration("on_fall"),
                                  "require_policy": LaunchConfiguration("autostart"), **priority}]),
    ]
    return LaunchDescription(args + nodes)
