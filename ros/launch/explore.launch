<!-- explore_ros on a robot: the next-best-view node, its belief from the map topic (or from scans).
       ROS_PACKAGE_PATH=$PWD/build/ros:/usr/share roslaunch explore explore.launch config:=$PWD/configs/real2d_maps.yaml
     Topics, parameters and frames: docs/ROS.md. Remap map, scan or move_base_simple/goal to your robot's names. -->
<launch>
  <arg name="config" />
  <arg name="policy" default="average_entropy" />
  <arg name="global_frame" default="map" />
  <arg name="robot_frame" default="base_link" />
  <arg name="candidates" default="300" />
  <arg name="rviz" default="false" />
  <node pkg="explore" type="explore_ros" name="explore_ros" output="screen" required="true">
    <param name="config" value="$(arg config)" />
    <param name="policy" value="$(arg policy)" />
    <param name="global_frame" value="$(arg global_frame)" />
    <param name="robot_frame" value="$(arg robot_frame)" />
    <param name="candidates" value="$(arg candidates)" />
  </node>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find explore)/explore.rviz" />
</launch>
