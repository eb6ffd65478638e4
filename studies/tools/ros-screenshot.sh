#!/usr/bin/env bash
# The RViz picture of docs/ROS.md: the closed loop (explore_ros_sim + explore_ros) on the quickstart
# world, drawn by RViz headless under Xvfb, saved as docs/ros/rviz_closed_loop.png. Needs xvfb, rviz and
# imagemagick (apt install xvfb rviz imagemagick) and the ROS build. Usage: studies/tools/ros-screenshot.sh
# (or scripts/study.py studies/ros-screenshot.yaml)
set -euo pipefail
launch= core= xvfb=
cd "$(dirname "$0")/../.."
tmp=$(mktemp -d)
port=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI=http://127.0.0.1:$port ROS_IP=127.0.0.1 ROS_HOME=$tmp ROS_LOG_DIR=$tmp/log
export ROS_PACKAGE_PATH=$PWD/build/ros:${ROS_PACKAGE_PATH:-/usr/share}  # Debian's ROS packages are in /usr/share
export DISPLAY=:97 LIBGL_ALWAYS_SOFTWARE=1
Xvfb :97 -screen 0 1000x760x24 >"$tmp/xvfb.log" 2>&1 &
xvfb=$!
roscore -p "$port" >"$tmp/roscore.log" 2>&1 &
core=$!
trap 'kill $launch $core $xvfb 2>/dev/null || true; wait 2>/dev/null || true; [[ -n ${KEEP:-} ]] || rm -rf "$tmp"' EXIT
sleep 4
roslaunch explore sim_closed_loop.launch config:="$PWD/configs/quickstart.yaml" instance:=0 rviz:=true >"$tmp/launch.log" 2>&1 &
launch=$!
sleep 25  # RViz starts, the loop runs its 20 views
mkdir -p docs/ros
import -window root -display :97 "$tmp/shot.png"
convert "$tmp/shot.png" -resize 800x -colors 128 -strip docs/ros/rviz_closed_loop.png
echo "ros-screenshot: wrote docs/ros/rviz_closed_loop.png ($(stat -c %s docs/ros/rviz_closed_loop.png) bytes)"
