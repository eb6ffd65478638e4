about: >
  The RViz picture of docs/ROS.md: the closed loop (explore_ros_sim + explore_ros) on the quickstart
  world, drawn by RViz headless under Xvfb, saved as docs/ros/rviz_closed_loop.png
  (studies/tools/ros-screenshot.sh, which starts Xvfb, roscore and the launch file, and stops them).
  Needs xvfb, rviz and imagemagick (apt install xvfb rviz imagemagick) and the ROS build. Drawn again
  every time.
out: out/ros-screenshot
runs:
  - name: screenshot
    needs: build/ros/explore/explore_ros
    command: {argv: [studies/tools/ros-screenshot.sh]}
