<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>exo_gait</name>
  <version>0.1.0</version>
  <description>
    Learning exoskeleton assistance for pathological gait on a planar musculoskeletal model
    (H0914, 9 DoF, 14 Geyer-Herr muscles) in MuJoCo, by inverse reinforcement learning
    (GAIL / VAIL on PPO), with rclpy nodes for simulator, reflex controller, assist policy and
    DTW evaluator.
  </description>
  <maintainer email="exo_gait@example.org">exo_gait developers</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>ament_python</buildtool_depend>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>launch</exec_depend>
  <exec_depend>launch_ros</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-tqdm</exec_depend>
  <!-- Not in rosdep for every platform: install with `pip install -r requirements.txt`
       (mujoco >= 4.0, numba, torch == 2.13.0, cma, mcap). -->
  <exec_depend>python3-pip</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
