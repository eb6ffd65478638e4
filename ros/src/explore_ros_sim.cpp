// explore_ros_sim: a simulated robot for explore_ros (docs/ROS.md). It holds one instance of an explore
// configuration (its ground-truth world and node set, as `explore eval` builds them), publishes the
// nodes as candidates, the laser scan and tf of a robot that teleports to each goal it receives, the
// true coverage so far, and the true map for RViz. With explore_ros it is a closed loop on one machine.
#include <geometry_msgs/PoseArray.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/Float64.h>
#include <std_msgs/Int32.h>
#include <tf2/LinearMath/Matrix3x3.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>
#include <visualization_msgs/Marker.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <mutex>
#include <string>

#include "explore/environment.h"
#include "explore/simulation.h"

namespace {

using explore::Pose;

geometry_msgs::Quaternion quaternion_of(const Pose& p) {
  tf2::Quaternion q;
  q.setRPY(p.roll, p.pitch, p.heading);
  geometry_msgs::Quaternion m;
  m.x = q.x(), m.y = q.y(), m.z = q.z(), m.w = q.w();
  return m;
}

class SimNode {
 public:
  SimNode() : pnh_("~") {
    std::string config;
    if (!pnh_.getParam("config", config))
      throw std::runtime_error("~config: the explore configuration file is required");
    const int instance = pnh_.param("instance", 0);
    const std::string split = pnh_.param<std::string>("split", "dev");
    env_ = std::make_unique<explore::Environment>(explore::EnvironmentOptions{config, {}, split});
    if (env_->dims() != 2)
      throw std::runtime_error(config + ": the simulator drives a 2D laser robot; give a 2D world");
    if (instance < 0 || static_cast<std::size_t>(instance) >= env_->instance_count())
      throw std::runtime_error("~instance must be in [0, " + std::to_string(env_->instance_count()) + ")");
    env_->reset(static_cast<std::size_t>(instance));
    pnh_.param<std::string>("global_frame", global_frame_, "map");
    pnh_.param<std::string>("robot_frame", robot_frame_, "base_link");
    pnh_.param<std::string>("sensor_frame", sensor_frame_, "base_laser");
    pose_ = env_->nodes().front();
    scan_pub_ = nh_.advertise<sensor_msgs::LaserScan>("scan", 10);
    candidates_pub_ = nh_.advertise<geometry_msgs::PoseArray>("candidates", 1, true);
    coverage_pub_ = nh_.advertise<std_msgs::Float64>("coverage", 10, true);
    node_pub_ = pnh_.advertise<std_msgs::Int32>("node", 10, true);
    truth_pub_ = pnh_.advertise<nav_msgs::OccupancyGrid>("map_truth", 1, true);
    obstacles_pub_ = pnh_.advertise<visualization_msgs::Marker>("obstacles", 1, true);
    goal_sub_ = nh_.subscribe("move_base_simple/goal", 10, &SimNode::on_goal, this);
    geometry_msgs::TransformStamped mount;  // the laser at the robot's origin
    mount.header.stamp = ros::Time::now();
    mount.header.frame_id = robot_frame_, mount.child_frame_id = sensor_frame_;
    mount.transform.rotation.w = 1.0;
    static_tf_.sendTransform(mount);
    publish_truth();
    tf_timer_ = nh_.createTimer(ros::Duration(0.1), [this](const ros::TimerEvent&) {
      std::lock_guard<std::mutex> lock(mutex_);
      publish_tf(ros::Time::now());
    });
    ROS_INFO("explore_ros_sim: instance %d of %s, %zu nodes", instance, config.c_str(), env_->nodes().size());
  }

  /// Waits for the planner to listen, then publishes the candidates and the first scan from the start.
  void start() {
    while (ros::ok() && (scan_pub_.getNumSubscribers() == 0 || candidates_pub_.getNumSubscribers() == 0))
      ros::Duration(0.05).sleep();
    std::lock_guard<std::mutex> lock(mutex_);
    geometry_msgs::PoseArray nodes;
    nodes.header.frame_id = global_frame_;
    nodes.header.stamp = ros::Time::now();
    for (const Pose& p : env_->nodes()) {
      geometry_msgs::Pose m;
      m.position.x = p.x, m.position.y = p.y, m.orientation = quaternion_of(p);
      nodes.poses.push_back(m);
    }
    candidates_pub_.publish(nodes);
    ros::Duration(0.2).sleep();  // the candidates first, so that the start is known as visited
    sense();
  }

 private:
  void on_goal(const geometry_msgs::PoseStamped::ConstPtr& goal) {
    std::lock_guard<std::mutex> lock(mutex_);
    tf2::Quaternion q(goal->pose.orientation.x, goal->pose.orientation.y, goal->pose.orientation.z,
                      goal->pose.orientation.w);
    double roll = 0, pitch = 0, yaw = 0;
    tf2::Matrix3x3(q).getRPY(roll, pitch, yaw);
    const auto& nodes = env_->nodes();
    int k = -1;
    for (std::size_t i = 0; i < nodes.size() && k < 0; ++i)
      if (std::abs(nodes[i].x - goal->pose.position.x) < 1e-6 && std::abs(nodes[i].y - goal->pose.position.y) < 1e-6 &&
          std::abs(std::remainder(nodes[i].heading - yaw, 2 * M_PI)) < 1e-6)
        k = static_cast<int>(i);
    if (k < 0) {
      ROS_ERROR("explore_ros_sim: goal (%g, %g, %g) is not a node of the instance; ignored", goal->pose.position.x,
                goal->pose.position.y, yaw);
      return;
    }
    try {
      env_->step(k);  // the robot teleports there: its travel is the straight line
    } catch (const std::exception& e) {
      ROS_ERROR("explore_ros_sim: goal node %d refused: %s", k, e.what());
      return;
    }
    pose_ = nodes[static_cast<std::size_t>(k)];
    std_msgs::Int32 n;
    n.data = k;
    node_pub_.publish(n);
    sense();
  }

  /// tf at the robot's pose, then the scan taken there, with the same stamp; then the coverage.
  void sense() {
    const ros::Time now = ros::Time::now();
    publish_tf(now);
    const auto& laser = env_->sensor().laser;
    const explore::LaserScan scan = explore::simulate_laser_scan(env_->world(), pose_, laser);
    sensor_msgs::LaserScan m;
    m.header.stamp = now;
    m.header.frame_id = sensor_frame_;
    const double fov = laser.fov_deg * M_PI / 180.0;
    m.angle_increment = static_cast<float>(fov / laser.rays);
    m.angle_min = static_cast<float>(-fov / 2 + fov / (2 * laser.rays));
    m.angle_max = static_cast<float>(-fov / 2 + fov / (2 * laser.rays) + fov * (laser.rays - 1) / laser.rays);
    m.range_min = 0.0f;
    m.range_max = static_cast<float>(laser.range);
    for (double r : scan.ranges)
      m.ranges.push_back(std::isfinite(r) ? static_cast<float>(r) : std::numeric_limits<float>::infinity());
    scan_pub_.publish(m);
    std_msgs::Float64 c;
    c.data = env_->total_reward();
    coverage_pub_.publish(c);
  }

  void publish_tf(const ros::Time& stamp) {
    geometry_msgs::TransformStamped t;
    t.header.stamp = stamp;
    t.header.frame_id = global_frame_, t.child_frame_id = robot_frame_;
    t.transform.translation.x = pose_.x, t.transform.translation.y = pose_.y;
    t.transform.rotation = quaternion_of(pose_);
    tf_.sendTransform(t);
  }

  void publish_truth() {
    const explore::World& w = env_->world();
    nav_msgs::OccupancyGrid m;
    m.header.frame_id = global_frame_;
    m.header.stamp = ros::Time::now();
    m.info.width = static_cast<std::uint32_t>(w.geometry.width),
    m.info.height = static_cast<std::uint32_t>(w.geometry.height);
    m.info.resolution = static_cast<float>(w.geometry.resolution);
    m.info.origin.position.x = w.geometry.origin_x, m.info.origin.position.y = w.geometry.origin_y;
    m.info.origin.orientation.w = 1.0;
    for (explore::CellState s : w.cells)
      m.data.push_back(s == explore::CellState::Occupied ? 100 : s == explore::CellState::Free ? 0 : -1);
    truth_pub_.publish(m);
    // The same walls as one marker of cubes, for viewers without RViz's map shaders.
    visualization_msgs::Marker cubes;
    cubes.header = m.header;
    cubes.ns = "obstacles";
    cubes.type = visualization_msgs::Marker::CUBE_LIST;
    cubes.pose.orientation.w = 1.0;
    cubes.scale.x = cubes.scale.y = w.geometry.resolution, cubes.scale.z = 0.1;
    cubes.color.r = cubes.color.g = cubes.color.b = 0.85f, cubes.color.a = 1.0f;
    for (int y = 0; y < w.geometry.height; ++y)
      for (int x = 0; x < w.geometry.width; ++x)
        if (w.cells[w.geometry.index(x, y)] == explore::CellState::Occupied) {
          geometry_msgs::Point p;
          p.x = w.geometry.origin_x + (x + 0.5) * w.geometry.resolution;
          p.y = w.geometry.origin_y + (y + 0.5) * w.geometry.resolution;
          cubes.points.push_back(p);
        }
    obstacles_pub_.publish(cubes);
  }

  ros::NodeHandle nh_, pnh_;
  std::unique_ptr<explore::Environment> env_;
  tf2_ros::TransformBroadcaster tf_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
  ros::Publisher scan_pub_, candidates_pub_, coverage_pub_, node_pub_, truth_pub_, obstacles_pub_;
  ros::Subscriber goal_sub_;
  ros::Timer tf_timer_;
  std::mutex mutex_;
  std::string global_frame_, robot_frame_, sensor_frame_;
  Pose pose_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "explore_ros_sim");
  try {
    SimNode node;
    ros::AsyncSpinner spinner(1);
    spinner.start();
    node.start();
    ros::waitForShutdown();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "explore_ros_sim: %s\n", e.what());  // rosconsole may not be up yet
    ROS_FATAL("explore_ros_sim: %s", e.what());
    return 1;
  }
  return 0;
}
