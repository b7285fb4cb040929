<?xml version="1.0"?>
<package format="2">
  <name>cassie_irl</name>
  <version>0.1.0</version>
  <description>
    Bipedal locomotion reward learning from demonstrations for the Cassie robot: a MuJoCo 2.2
    simulation core, an imitation expert (SAC), Inverse Policy Mirror Descent, reward analysis
    (VDN + Integrated Gradients) and adaptation to rough terrain, as a ROS 1 node graph.
  </description>
  <maintainer email="dev@cassie-irl.invalid">cassie_irl developers</maintainer>
  <license>MIT</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>urdf</depend>
  <depend>rosbag</depend>
  <depend>visualization_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>rviz</exec_depend>
  <!-- system libraries, all from Debian's archive (scripts/install_deps.sh) -->
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>urdfdom</depend>
  <depend>tinyxml2</depend>
  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
