<?xml version="1.0"?>
<package format="3">
  <name>deck_landing</name>
  <version>0.1.0</version>
  <description>
    Vision-based approach and landing of a quadrotor on a moving vessel deck, after Wang and Bai
    (J Intell Robot Syst, 2017): red-LED and 'H'-sign detectors, a shared estimator, approach and
    landing controllers as pluginlib plugins, a mission state machine, and a Bullet drone-and-deck
    simulator that publishes what the drone's sensors would see.
  </description>
  <maintainer email="deck-landing@example.org">deck_landing developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>roscpp</depend>
  <depend>roslib</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_eigen</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>image_transport</depend>
  <depend>rosbag</depend>
  <depend>dynamic_reconfigure</depend>
  <depend>eigen</depend>
  <depend>bullet</depend>
  <depend>yaml-cpp</depend>
  <depend>libopencv-dev</depend>
  <depend>libjpeg</depend>
  <depend>libpng-dev</depend>

  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <exec_depend>rviz</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>gtest</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
    <deck_landing plugin="${prefix}/controller_plugins.xml"/>
  </export>
</package>
