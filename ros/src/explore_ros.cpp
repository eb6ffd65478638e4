// explore_ros: the next-best-view node (docs/ROS.md). A shell over explore::Planner: the belief comes
// from a map (nav_msgs/OccupancyGrid + map_msgs/OccupancyGridUpdate), from laser scans or from depth
// point clouds with their poses from tf; candidates are sampled in known free space or given on a
// topic; each decision is published as a goal, with the views so far and the scored candidates.
#include <geometry_msgs/PoseArray.h>
#include <geometry_msgs/PoseStamped.h>
#include <map_msgs/OccupancyGridUpdate.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <std_srvs/Trigger.h>
#include <tf2/LinearMath/Matrix3x3.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include "explore/planner.h"

namespace {

using explore::Pose;

/// A tf transform as a Pose (ZYX yaw, pitch, roll; explore's pitch is positive looking down, which is
/// the right-handed rotation about y).
Pose pose_of(const geometry_msgs::Transform& t) {
  tf2::Quaternion q(t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w);
  double roll = 0, pitch = 0, yaw = 0;
  tf2::Matrix3x3(q).getRPY(roll, pitch, yaw);
  Pose p;
  p.x = t.translation.x, p.y = t.translation.y, p.z = t.translation.z;
  p.heading = yaw, p.pitch = pitch, p.roll = roll;
  return p;
}

Pose pose_of(const geometry_msgs::Pose& m) {
  geometry_msgs::Transform t;
  t.translation.x = m.position.x, t.translation.y = m.position.y, t.translation.z = m.position.z;
  t.rotation = m.orientation;
  return pose_of(t);
}

geometry_msgs::Pose message_of(const Pose& p) {
  tf2::Quaternion q;
  q.setRPY(p.roll, p.pitch, p.heading);
  geometry_msgs::Pose m;
  m.position.x = p.x, m.position.y = p.y, m.position.z = p.z;
  m.orientation.x = q.x(), m.orientation.y = q.y(), m.orientation.z = q.z(), m.orientation.w = q.w();
  return m;
}

double angle_gap(double a, double b) { return std::abs(std::remainder(a - b, 2 * M_PI)); }

class ExploreNode {
 public:
  ExploreNode() : pnh_("~"), listener_(tf_) {
    std::string config;
    if (!pnh_.getParam("config", config))
      throw std::runtime_error("~config: the explore configuration file is required");
    std::vector<std::string> overrides;
    std::string policy;
    if (pnh_.getParam("policy", policy)) overrides.push_back("planner.policy=" + policy);
    int threads = 0;  // ~threads: those that cast candidate views and walk their gains (0 = every core)
    if (pnh_.getParam("threads", threads)) overrides.push_back("threads=" + std::to_string(threads));
    planner_ = std::make_unique<explore::Planner>(explore::Planner::from_config_file(config, overrides));
    // ~seed: the random policy's draws only (the config's seed places its worlds). An int, or a string
    // (decimal or 0x hex) for the 64-bit seeds explore eval records, which ROS int parameters cannot hold.
    XmlRpc::XmlRpcValue seed;
    if (pnh_.getParam("seed", seed)) {
      explore::PlannerConfig c = planner_->config();
      if (seed.getType() == XmlRpc::XmlRpcValue::TypeInt && static_cast<int>(seed) >= 0) {
        c.seed = static_cast<std::uint64_t>(static_cast<int>(seed));
      } else if (seed.getType() == XmlRpc::XmlRpcValue::TypeString) {
        const std::string text = seed;
        std::size_t used = 0;
        try {
          c.seed = std::stoull(text, &used, 0);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used != text.size() || text.empty() || text[0] == '-')
          throw std::runtime_error("~seed: '" + text + "' is not an unsigned integer");
      } else {
        throw std::runtime_error("~seed: must be an unsigned integer (a string for seeds above 2^31)");
      }
      planner_ = std::make_unique<explore::Planner>(std::move(c));
    }
    // ~budget replaces the configuration's B (a learned policy's features are scaled by B: give the
    // budget it was trained for); ~steps is at most its horizon T.
    double budget = 0;
    if (pnh_.getParam("budget", budget)) {
      if (!(budget >= 0)) throw std::runtime_error("~budget must be >= 0 (metres)");
      explore::PlannerConfig c = planner_->config();
      c.episode.budget = budget;
      planner_ = std::make_unique<explore::Planner>(std::move(c));
    }
    const auto& pc = planner_->config();
    budget_ = pc.episode.budget;
    steps_ = pnh_.param("steps", pc.episode.horizon);
    if (steps_ < 1 || steps_ > pc.episode.horizon)
      throw std::runtime_error("~steps must be in [1, horizon " + std::to_string(pc.episode.horizon) + "]");
    pnh_.param<std::string>("global_frame", global_frame_, "map");
    pnh_.param<std::string>("robot_frame", robot_frame_, "base_link");
    pnh_.param("candidates", candidate_count_, 300);
    pnh_.param("sample_candidates", sample_candidates_, true);
    pnh_.param("candidate_seed", candidate_seed_, 7);
    pnh_.param("goal_tolerance", goal_tolerance_, 0.05);
    pnh_.param("tf_timeout", tf_timeout_, 0.5);
    running_ = pnh_.param("autostart", true);
    goal_pub_ = nh_.advertise<geometry_msgs::PoseStamped>("move_base_simple/goal", 10);
    path_pub_ = pnh_.advertise<nav_msgs::Path>("views", 1, true);
    route_pub_ = pnh_.advertise<nav_msgs::Path>("route", 1, true);
    marker_pub_ = pnh_.advertise<visualization_msgs::MarkerArray>("candidate_markers", 1, true);
    map_sub_ = nh_.subscribe("map", 1, &ExploreNode::on_map, this);
    update_sub_ = nh_.subscribe("map_updates", 10, &ExploreNode::on_map_update, this);
    scan_sub_ = nh_.subscribe("scan", 5, &ExploreNode::on_scan, this);
    cloud_sub_ = nh_.subscribe("points", 2, &ExploreNode::on_cloud, this);
    candidate_sub_ = nh_.subscribe("candidates", 1, &ExploreNode::on_candidates, this);
    start_srv_ = pnh_.advertiseService("start", &ExploreNode::on_start, this);
    stop_srv_ = pnh_.advertiseService("stop", &ExploreNode::on_stop, this);
    next_srv_ = pnh_.advertiseService("next_view", &ExploreNode::on_next_view, this);
    ROS_INFO("explore_ros: policy %s, budget %g m, %d steps, %s", pc.policy.c_str(), budget_, steps_,
             running_ ? "running" : "waiting for ~start");
  }

 private:
  // --- inputs ---------------------------------------------------------------------------------------

  void on_map(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto& i = msg->info;
    if (i.width == 0 || i.height == 0 || !(i.resolution > 0) ||
        msg->data.size() != static_cast<std::size_t>(i.width) * i.height) {
      ROS_ERROR("explore_ros: map rejected: %u x %u cells at resolution %g with %zu values", i.width, i.height,
                i.resolution, msg->data.size());
      return;
    }
    map_ = *msg;
    have_map_ = true;
    apply_map();
  }

  void on_map_update(const map_msgs::OccupancyGridUpdate::ConstPtr& u) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!have_map_) return;
    const auto& i = map_.info;
    if (u->x < 0 || u->y < 0 || u->x + u->width > i.width || u->y + u->height > i.height ||
        u->data.size() != static_cast<std::size_t>(u->width) * u->height) {
      ROS_ERROR("explore_ros: map update rejected: %u x %u at (%d, %d) with %zu values for a %u x %u map", u->width,
                u->height, u->x, u->y, u->data.size(), i.width, i.height);
      return;
    }
    for (std::uint32_t r = 0; r < u->height; ++r)
      std::copy_n(u->data.begin() + static_cast<std::ptrdiff_t>(r) * u->width, u->width,
                  map_.data.begin() + static_cast<std::ptrdiff_t>(u->y + r) * i.width + u->x);
    apply_map();
  }

  void apply_map() {
    const auto& i = map_.info;
    const auto& o = i.origin.orientation;  // identity, or all zero (an unset quaternion)
    if (std::abs(o.x) > 1e-9 || std::abs(o.y) > 1e-9 || std::abs(o.z) > 1e-9) {
      ROS_ERROR_THROTTLE(10, "explore_ros: map rejected: a rotated map origin is not supported");
      return;
    }
    explore::OccupancyGridMap m;
    m.width = static_cast<int>(i.width), m.height = static_cast<int>(i.height), m.resolution = i.resolution;
    m.origin_x = i.origin.position.x, m.origin_y = i.origin.position.y;
    m.data = map_.data;
    try {
      planner_->set_belief(m);
      if (!given_candidates_) sample();
      sensed_ = true;
      maybe_decide();
    } catch (const std::exception& e) {
      ROS_ERROR("explore_ros: map rejected: %s", e.what());
    }
  }

  void on_scan(const sensor_msgs::LaserScan::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    Pose pose;
    if (!lookup(msg->header.frame_id, msg->header.stamp, pose)) return;
    pose = snap(pose);
    explore::LaserScan scan;
    const auto& laser = planner_->config().sensor.laser;
    const double fov = laser.fov_deg * M_PI / 180.0;
    // A scan of the configured laser (its rays, float32-rounded) is integrated with the laser's own ray
    // angles, bit for bit those of the simulation; any other scan with its own.
    const bool configured = static_cast<int>(msg->ranges.size()) == laser.rays &&
                            std::abs(msg->angle_min - (-fov / 2 + fov / (2 * laser.rays))) < 1e-5 &&
                            std::abs(msg->angle_increment - fov / laser.rays) < 1e-6;
    if (configured) scan.angles = explore::laser_ray_offsets(pose, laser);
    for (std::size_t r = 0; r < msg->ranges.size(); ++r) {
      if (!configured) scan.angles.push_back(msg->angle_min + static_cast<double>(r) * msg->angle_increment);
      const float v = msg->ranges[r];
      // float32 rounding may put a return a hair before the surface it hit: one ulp past it instead.
      const bool valid = std::isfinite(v) && v >= msg->range_min && v <= msg->range_max;
      scan.ranges.push_back(valid ? static_cast<double>(std::nextafter(v, std::numeric_limits<float>::infinity()))
                                  : std::numeric_limits<double>::infinity());
    }
    try {
      planner_->integrate(scan, pose);
      measured();
    } catch (const std::exception& e) {
      ROS_ERROR("explore_ros: scan rejected: %s", e.what());
    }
  }

  void on_cloud(const sensor_msgs::PointCloud2::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    Pose pose;
    geometry_msgs::TransformStamped T;
    if (!lookup(msg->header.frame_id, msg->header.stamp, pose, &T)) return;
    // Points into the world, then into the body frame of the sensor pose (explore's convention).
    tf2::Quaternion q(T.transform.rotation.x, T.transform.rotation.y, T.transform.rotation.z, T.transform.rotation.w);
    const tf2::Matrix3x3 R_W_S(q);
    tf2::Quaternion qb;
    qb.setRPY(pose.roll, pose.pitch, pose.heading);
    const tf2::Matrix3x3 R_B_W = tf2::Matrix3x3(qb).transpose();
    explore::PointCloud cloud;
    try {
      sensor_msgs::PointCloud2ConstIterator<float> x(*msg, "x"), y(*msg, "y"), z(*msg, "z");
      for (; x != x.end(); ++x, ++y, ++z) {
        const tf2::Vector3 p_B = R_B_W * (R_W_S * tf2::Vector3(*x, *y, *z));
        cloud.points.push_back({p_B.x(), p_B.y(), p_B.z()});
      }
      planner_->integrate(cloud, pose);
      measured();
    } catch (const std::exception& e) {
      ROS_ERROR("explore_ros: point cloud rejected: %s", e.what());
    }
  }

  void on_candidates(const geometry_msgs::PoseArray::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<Pose> poses;
    for (const auto& p : msg->poses) poses.push_back(pose_of(p));
    try {
      planner_->set_candidates(poses);
      given_candidates_ = true;
      maybe_decide();  // which marks the candidate the robot stands on visited
    } catch (const std::exception& e) {
      ROS_ERROR("explore_ros: candidates rejected: %s", e.what());
    }
  }

  // --- decisions ------------------------------------------------------------------------------------

  /// After a scan or a cloud: the belief is usable; candidates if there are none yet; maybe a decision.
  void measured() {
    sensed_ = true;
    if (!given_candidates_ && planner_->candidates().empty()) sample();
    maybe_decide();
  }

  void sample() {
    if (!sample_candidates_ || (planner_->config().grid.volumetric() && !sensed_)) return;
    try {
      planner_->sample_candidates(candidate_count_, static_cast<std::uint64_t>(candidate_seed_));
    } catch (const std::exception& e) {
      ROS_WARN_THROTTLE(5, "explore_ros: no candidates yet: %s", e.what());
    }
  }

  /// Decides when running, with a belief, candidates and steps left, and the robot at its last goal.
  void maybe_decide() {
    if (!running_ || !sensed_ || step_ >= steps_ || planner_->candidates().empty()) return;
    Pose at;
    if (!robot_pose(at)) return;
    track(at);
    if (goal_active_ && std::hypot(at.x - goal_.x, at.y - goal_.y) > goal_tolerance_) return;  // still driving
    const int here = candidate_at(at);
    if (here >= 0) planner_->mark_visited(here);  // where the robot stands has been seen
    decide(at, true);
  }

  /// One next_view; publishes the goal when `publish`. Returns false when nothing is feasible.
  bool decide(const Pose& at, bool publish, std::string* summary = nullptr) {
    const double left = std::max(0.0, budget_ - travelled_);
    const explore::ViewChoice v = planner_->next_view(at, left, steps_ - step_, travelled_);
    if (v.index < 0) {
      publish_markers(v);
      if (publish) ROS_INFO("explore_ros: no candidate is reachable within the %g m left; done", left);
      if (publish) step_ = steps_;
      return false;
    }
    if (summary) {
      std::ostringstream s;
      s << "index " << v.index << " x " << v.pose.x << " y " << v.pose.y << " z " << v.pose.z << " heading "
        << v.pose.heading << " score " << v.scores[static_cast<std::size_t>(v.index)];
      *summary = s.str();
    }
    if (!publish) {
      planner_->mark_visited(v.index, false);  // asked once, without driving: the choice is not taken
      publish_markers(v);
      return true;
    }
    ++step_;
    goal_ = v.pose, goal_active_ = true;
    geometry_msgs::PoseStamped g;
    g.header.frame_id = global_frame_;
    g.header.stamp = ros::Time::now();
    g.pose = message_of(v.pose);
    goal_pub_.publish(g);  // first: the markers and the path are for people, the goal for the robot
    views_.header = g.header;
    views_.poses.push_back(g);
    path_pub_.publish(views_);
    // The route the budget was priced with: a straight segment, or (travel.known: belief) the cells of a
    // route on the belief, around the walls it holds.
    nav_msgs::Path route;
    route.header = g.header;
    for (const Pose& p : v.route) {
      geometry_msgs::PoseStamped s;
      s.header = g.header;
      s.pose = message_of(p);
      route.poses.push_back(s);
    }
    route_pub_.publish(route);
    publish_markers(v);
    return true;
  }

  void publish_markers(const explore::ViewChoice& v) {
    visualization_msgs::MarkerArray markers;
    visualization_msgs::Marker clear;
    clear.action = visualization_msgs::Marker::DELETEALL;
    markers.markers.push_back(clear);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (double s : v.scores)
      if (std::isfinite(s)) lo = std::min(lo, s), hi = std::max(hi, s);
    const auto& cands = planner_->candidates();
    // Arrows a fortieth of the map across, at least half a metre, so that they read at any map size.
    const auto& grid = planner_->config().grid;
    const double length = std::max(0.5, 0.025 * std::hypot(grid.width, grid.height) * grid.resolution);
    for (std::size_t i = 0; i < cands.size(); ++i) {
      visualization_msgs::Marker m;
      m.header.frame_id = global_frame_;
      m.header.stamp = ros::Time::now();
      m.ns = "candidates";
      m.id = static_cast<int>(i);
      m.type = visualization_msgs::Marker::ARROW;
      m.pose = message_of(cands[i]);
      const bool chosen = static_cast<int>(i) == v.index;
      m.scale.x = (chosen ? 2.0 : 1.0) * length, m.scale.y = m.scale.z = (chosen ? 0.4 : 0.16) * length;
      const double s = v.scores[i];
      const double t = std::isfinite(s) && hi > lo ? (s - lo) / (hi - lo) : 0.0;
      m.color.a = v.feasible[i] ? 0.9 : 0.25;
      if (chosen)
        m.color.r = 1.0, m.color.g = 0.1, m.color.b = 1.0;  // magenta: the chosen view
      else
        m.color.r = static_cast<float>(t), m.color.g = static_cast<float>(0.3 + 0.5 * t),
        m.color.b = static_cast<float>(1 - t);
      markers.markers.push_back(m);
    }
    marker_pub_.publish(markers);
  }

  // --- services -------------------------------------------------------------------------------------

  bool on_start(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    std::lock_guard<std::mutex> lock(mutex_);
    running_ = true;
    res.success = true, res.message = "running";
    maybe_decide();
    return true;
  }

  bool on_stop(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    std::lock_guard<std::mutex> lock(mutex_);
    running_ = false;
    res.success = true, res.message = "stopped";
    return true;
  }

  bool on_next_view(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    std::lock_guard<std::mutex> lock(mutex_);
    Pose at;
    if (!sensed_ || planner_->candidates().empty() || !robot_pose(at)) {
      res.success = false, res.message = "no belief, candidates or robot pose yet";
      return true;
    }
    try {
      res.success = decide(at, false, &res.message);
      if (!res.success) res.message = "no candidate is reachable within the budget left";
    } catch (const std::exception& e) {
      res.success = false, res.message = e.what();
    }
    return true;
  }

  // --- poses ----------------------------------------------------------------------------------------

  bool lookup(const std::string& frame, const ros::Time& stamp, Pose& pose,
              geometry_msgs::TransformStamped* out = nullptr) {
    try {
      const auto T = tf_.lookupTransform(global_frame_, frame, stamp, ros::Duration(tf_timeout_));
      pose = pose_of(T.transform);
      if (out) *out = T;
      return true;
    } catch (const tf2::TransformException& e) {
      ROS_WARN_THROTTLE(2, "explore_ros: no transform %s -> %s: %s; waiting (no goal)", global_frame_.c_str(),
                        frame.c_str(), e.what());
      return false;
    }
  }

  bool robot_pose(Pose& pose) {
    if (!lookup(robot_frame_, ros::Time(0), pose)) return false;
    pose = snap(pose);
    return true;
  }

  /// The candidate at `p` (within 1 µm and 1 µrad), or −1.
  int candidate_at(const Pose& p) const {
    const auto& c = planner_->candidates();
    for (std::size_t i = 0; i < c.size(); ++i)
      if (std::abs(c[i].x - p.x) < 1e-6 && std::abs(c[i].y - p.y) < 1e-6 && std::abs(c[i].z - p.z) < 1e-6 &&
          angle_gap(c[i].heading, p.heading) < 1e-6 && angle_gap(c[i].pitch, p.pitch) < 1e-6)
        return static_cast<int>(i);
    return -1;
  }

  /// A pose that tf rounded on its way (a quaternion and back) is the candidate's own pose.
  Pose snap(const Pose& p) const {
    const int k = candidate_at(p);
    return k < 0 ? p : planner_->candidates()[static_cast<std::size_t>(k)];
  }

  /// The budget is spent by the distance the robot really travels.
  void track(const Pose& at) {
    if (have_last_) travelled_ += explore::distance(last_, at);  // as the offline episode measures it
    last_ = at, have_last_ = true;
  }

  ros::NodeHandle nh_, pnh_;
  tf2_ros::Buffer tf_;
  tf2_ros::TransformListener listener_;
  std::unique_ptr<explore::Planner> planner_;
  ros::Publisher goal_pub_, path_pub_, route_pub_, marker_pub_;
  ros::Subscriber map_sub_, update_sub_, scan_sub_, cloud_sub_, candidate_sub_;
  ros::ServiceServer start_srv_, stop_srv_, next_srv_;
  std::mutex mutex_;
  nav_msgs::OccupancyGrid map_;
  nav_msgs::Path views_;
  std::string global_frame_, robot_frame_;
  double budget_ = 0, goal_tolerance_ = 0.05, tf_timeout_ = 0.5, travelled_ = 0;
  int steps_ = 0, step_ = 0, candidate_count_ = 300, candidate_seed_ = 7;
  bool sample_candidates_ = true;
  bool running_ = true, sensed_ = false, have_map_ = false, given_candidates_ = false, goal_active_ = false;
  bool have_last_ = false;
  Pose goal_, last_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "explore_ros");
  try {
    ExploreNode node;
    ros::AsyncSpinner spinner(2);  // the tf listener's own thread answers lookups while a callback waits
    spinner.start();
    ros::waitForShutdown();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "explore_ros: %s\n", e.what());  // rosconsole may not be up yet
    ROS_FATAL("explore_ros: %s", e.what());
    return 1;
  }
  return 0;
}
