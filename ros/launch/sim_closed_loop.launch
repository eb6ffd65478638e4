<!-- A closed loop on one machine: explore_ros_sim (a robot that teleports to each goal, in one instance
     of an explore configuration) and explore_ros choosing its views from the simulated scans.
       ROS_PACKAGE_PATH=$PWD/build/ros:/usr/share roslaunch explore sim_closed_loop.launch config:=$PWD/configs/quickstart.yaml
     The goals and the coverage equal explore eval's episode of the same policy, seed and instance. -->
<launch>
  <arg name="config" />
  <arg name="instance" default="0" />
  <arg name="policy" default="average_entropy" />
  <arg name="seed" default="1" />
  <arg name="rviz" default="false" />
  <node pkg="explore" type="explore_ros_sim" name="explore_ros_sim" output="screen">
    <param name="config" value="$(arg config)" />
    <param name="instance" value="$(arg instance)" />
  </node>
  <node pkg="explore" type="explore_ros" name="explore_ros" output="screen">
    <param name="config" value="$(arg config)" />
    <param name="policy" value="$(arg policy)" />
    <param name="seed" value="$(arg seed)" />
    <param name="sample_candidates" value="false" />
  </node>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find explore)/explore.rviz" />
</launch>
