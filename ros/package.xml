<?xml version="1.0"?>
<!-- What roslaunch needs to find explore's nodes: the build puts this file, the nodes, the launch files
     and the RViz config into build/ros/explore; put build/ros on ROS_PACKAGE_PATH (docs/ROS.md). -->
<package format="2">
  <name>explore</name>
  <version>0.1.0</version>
  <description>Budgeted information gathering (ExpLOre): a next-best-view node and a simulated robot.</description>
  <maintainer email="explore@example.org">explore</maintainer>
  <license>BSD-3-Clause</license>
  <depend>roscpp</depend>
  <depend>tf2_ros</depend>
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>std_srvs</depend>
  <depend>map_msgs</depend>
</package>
