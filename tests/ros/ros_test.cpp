// The ROS 1 nodes (docs/ROS.md), end to end: a roscore of its own on 127.0.0.1 and a free port, the
// nodes as child processes, and this test as a ROS node that publishes, subscribes and calls services.
// - the closed loop of explore_ros_sim and explore_ros on an imported map gives exactly the path and
//   the coverage that `explore eval --episodes` records for the same policy, seed and instance;
// - a map published as nav_msgs/OccupancyGrid gives the same next view as the library on that grid;
// - ~start / ~stop, remapped topics, a missing tf (a warning, no goal) and malformed maps (a ROS error,
//   the node keeps running).
#include <geometry_msgs/PoseArray.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <gtest/gtest.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <netinet/in.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>
#include <signal.h>
#include <std_msgs/Float64.h>
#include <std_msgs/Int32.h>
#include <std_srvs/Trigger.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fcntl.h>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "explore/planner.h"
#include "explore/simulation.h"
#include "test_util.h"

namespace {

using explore::Pose;
using Clock = std::chrono::steady_clock;

std::string g_tmp;  // this run's folder: configs, logs, ROS_HOME

/// A child process (a node, roscore) that is stopped with SIGINT, then SIGKILL, when it goes out of scope.
class Process {
 public:
  explicit Process(std::vector<std::string> argv, const std::string& log) {
    pid_ = fork();
    if (pid_ == 0) {
      setpgid(0, 0);
      const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      dup2(fd, 1), dup2(fd, 2);
      std::vector<char*> args;
      for (auto& a : argv) args.push_back(a.data());
      args.push_back(nullptr);
      execvp(args[0], args.data());
      _exit(127);
    }
  }
  ~Process() { stop(); }
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;
  bool alive() const { return pid_ > 0 && waitpid(pid_, nullptr, WNOHANG) == 0; }
  void stop() {
    if (pid_ <= 0) return;
    kill(-pid_, SIGINT);
    for (int i = 0; i < 50 && waitpid(pid_, nullptr, WNOHANG) == 0; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    kill(-pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }

 private:
  pid_t pid_ = -1;
};

int free_port() {
  const int s = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t n = sizeof a;
  getsockname(s, reinterpret_cast<sockaddr*>(&a), &n);
  const int port = ntohs(a.sin_port);
  close(s);
  return port;
}

std::string hex(std::uint64_t v) {
  char s[32];
  std::snprintf(s, sizeof s, "0x%llx", static_cast<unsigned long long>(v));
  return s;
}

std::unique_ptr<Process> node(const std::string& name, const std::vector<std::string>& args, const std::string& log) {
  ros::param::del("/" + name);  // the parameter server keeps an earlier node's private parameters
  std::vector<std::string> argv = {std::string(EXPLORE_ROS_BIN_DIR) + "/" + name};  // its default node name
  argv.insert(argv.end(), args.begin(), args.end());
  return std::make_unique<Process>(argv, g_tmp + "/" + log + ".log");
}

/// Waits up to `seconds` for `done`, spinning the test's callbacks every `poll_ms`.
bool wait_for(const std::function<bool()>& done, double seconds, int poll_ms = 10) {
  const auto end = Clock::now() + std::chrono::duration<double>(seconds);
  while (Clock::now() < end) {
    ros::spinOnce();
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(poll_ms));
  }
  ros::spinOnce();
  return done();
}

std::string map_config() {
  static const std::string path = [] {
    explore_test::write_floor_plan(g_tmp + "/plan.pgm");
    const std::string p = g_tmp + "/map.yaml";
    explore_test::write_text(
        p,
        "seed: 11\nbudget: 30\nhorizon: 6\nnodes: 40\nsensor:\n  range: 6\n  rays: 48\n  fov_deg: 120\n"
        "world:\n  maps: ['" +
            g_tmp +
            "/plan.pgm']\n  resolution: 0.2\n"
            "travel: {cost: euclidean}\neval:\n  node_sets: 2\n");
    return p;
  }();
  return path;
}

/// Records what the loop does: the sim's node per goal, the coverage, the goals and the log lines.
struct Recorder {
  ros::NodeHandle nh;
  std::mutex m;
  std::vector<int> nodes;
  double coverage = -1;
  int goals = 0;
  std::vector<std::string> errors, warnings;
  ros::Subscriber a =
      nh.subscribe<std_msgs::Int32>("/explore_ros_sim/node", 100, [this](const std_msgs::Int32::ConstPtr& n) {
        std::lock_guard<std::mutex> l(m);
        nodes.push_back(n->data);
      });
  ros::Subscriber b = nh.subscribe<std_msgs::Float64>("/coverage", 100, [this](const std_msgs::Float64::ConstPtr& c) {
    std::lock_guard<std::mutex> l(m);
    coverage = c->data;
  });
  ros::Subscriber c = nh.subscribe<geometry_msgs::PoseStamped>("/move_base_simple/goal", 100,
                                                               [this](const geometry_msgs::PoseStamped::ConstPtr&) {
                                                                 std::lock_guard<std::mutex> l(m);
                                                                 ++goals;
                                                               });
  ros::Subscriber d = nh.subscribe<rosgraph_msgs::Log>("/rosout", 100, [this](const rosgraph_msgs::Log::ConstPtr& log) {
    std::lock_guard<std::mutex> l(m);
    if (log->level >= rosgraph_msgs::Log::ERROR)
      errors.push_back(log->msg);
    else if (log->level == rosgraph_msgs::Log::WARN)
      warnings.push_back(log->msg);
  });
  int goal_count() {
    std::lock_guard<std::mutex> l(m);
    return goals;
  }
  bool logged(const std::vector<std::string>& lines, const std::string& part) {
    std::lock_guard<std::mutex> l(m);
    for (const auto& s : lines)
      if (s.find(part) != std::string::npos) return true;
    return false;
  }
};

TEST(Ros, ClosedLoopWithTheSimulatorEqualsExploreEvalEpisodes) {
  const std::string config = map_config(), run = g_tmp + "/eval";
  const std::string cmd = std::string("'") + EXPLORE_BINARY + "' eval --config '" + config + "' --episodes --out '" +
                          run + "' --set 'policies=[average_entropy,unobserved_voxel,random]' >'" + g_tmp +
                          "/eval.log' 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << explore_test::read_text(g_tmp + "/eval.log");
  int compared = 0;
  for (const auto& e : explore_test::read_jsonl(run + "/episodes.jsonl")) {
    Recorder rec;
    const std::string policy = e["policy"].get<std::string>();
    const int instance = e["instance"].get<int>();
    std::vector<int> path = e["path"].get<std::vector<int>>();
    path.erase(path.begin());  // the start
    const std::string sim_log = "sim_" + std::to_string(compared), planner_log = "planner_" + std::to_string(compared);
    auto sim = node("explore_ros_sim", {"_config:=" + config, "_instance:=" + std::to_string(instance)}, sim_log);
    // The planner waits for ~start until this test hears the sim's node topic: it is latched, so a
    // subscription that connects late (a loaded machine) would hear only the last node of the loop.
    auto planner = node("explore_ros",
                        {"_config:=" + config, "_policy:=" + policy, "_sample_candidates:=false", "_tf_timeout:=5.0",
                         "_autostart:=false", "_seed:=" + hex(e["seed"].get<std::uint64_t>())},
                        planner_log);
    const auto logs = [&] {
      return "\n--- sim log:\n" + explore_test::read_text(g_tmp + "/" + sim_log + ".log") + "\n--- planner log:\n" +
             explore_test::read_text(g_tmp + "/" + planner_log + ".log");
    };
    ASSERT_TRUE(wait_for([&] { return rec.a.getNumPublishers() > 0; }, 30)) << "the sim's node topic" << logs();
    ASSERT_TRUE(ros::service::waitForService("/explore_ros/start", ros::Duration(30))) << logs();
    std_srvs::Trigger start;
    ASSERT_TRUE(ros::service::call("/explore_ros/start", start)) << logs();
    ASSERT_TRUE(wait_for(
        [&] {
          std::lock_guard<std::mutex> l(rec.m);
          return rec.nodes.size() >= path.size();
        },
        60))
        << policy << " on instance " << instance << ": " << rec.nodes.size() << " of " << path.size() << " goals"
        << logs();
    wait_for([] { return false; }, 0.3);  // nothing more may come
    std::lock_guard<std::mutex> l(rec.m);
    EXPECT_EQ(rec.nodes, path) << policy << " on instance " << instance;
    EXPECT_EQ(rec.coverage, e["final"].get<double>()) << policy << " on instance " << instance;  // exactly
    ++compared;
  }
  EXPECT_EQ(compared, 2 * 3);
}

/// Publishes a static tf map -> base_link at `at`.
void publish_robot(tf2_ros::StaticTransformBroadcaster& tf, const Pose& at) {
  geometry_msgs::TransformStamped t;
  t.header.stamp = ros::Time::now();
  t.header.frame_id = "map", t.child_frame_id = "base_link";
  t.transform.translation.x = at.x, t.transform.translation.y = at.y;
  tf2::Quaternion q;
  q.setRPY(0, 0, at.heading);
  t.transform.rotation.x = q.x(), t.transform.rotation.y = q.y(), t.transform.rotation.z = q.z(),
  t.transform.rotation.w = q.w();
  tf.sendTransform(t);
}

/// An 80 x 60 map at 0.25 m: a known free room with walls, unknown beyond.
nav_msgs::OccupancyGrid test_map() {
  nav_msgs::OccupancyGrid m;
  m.header.frame_id = "map";
  m.info.width = 80, m.info.height = 60, m.info.resolution = 0.25f;
  m.info.origin.orientation.w = 1.0;
  m.data.assign(80 * 60, -1);
  for (int y = 10; y < 40; ++y)
    for (int x = 10; x < 50; ++x)
      m.data[static_cast<std::size_t>(y) * 80 + x] = (x == 10 || y == 10 || y == 39) ? 100 : 0;
  return m;
}

std::string next_view(const std::string& service, bool* success = nullptr) {
  std_srvs::Trigger t;
  EXPECT_TRUE(ros::service::waitForService(service, ros::Duration(20))) << service;
  EXPECT_TRUE(ros::service::call(service, t)) << service;
  if (success) *success = t.response.success;
  return t.response.message;
}

TEST(Ros, AnOccupancyGridGivesTheLibrarysNextViewAndBadMapsAreRejected) {
  Recorder rec;
  ros::NodeHandle nh;
  tf2_ros::StaticTransformBroadcaster tf;
  ros::Publisher map_pub = nh.advertise<nav_msgs::OccupancyGrid>("/map", 1, true);
  const std::string config = std::string(EXPLORE_SOURCE_DIR) + "/configs/quickstart.yaml";
  auto planner =
      node("explore_ros",
           {"_config:=" + config, "_policy:=unobserved_voxel", "_autostart:=false", "_candidates:=60", "_budget:=40"},
           "grid_planner");
  // No tf yet: the node waits, says so, and answers no view.
  map_pub.publish(test_map());
  bool ok = true;
  EXPECT_TRUE(wait_for(
      [&] {
        EXPECT_NE(next_view("/explore_ros/next_view", &ok).find("no belief, candidates or robot pose"),
                  std::string::npos);
        EXPECT_FALSE(ok);
        return rec.logged(rec.warnings, "no transform map -> base_link");
      },
      20));
  // Malformed maps: a ROS error each, and the node keeps running.
  nav_msgs::OccupancyGrid bad = test_map();
  bad.data.pop_back();
  map_pub.publish(bad);
  EXPECT_TRUE(wait_for(
      [&] { return rec.logged(rec.errors, "map rejected: 80 x 60 cells at resolution 0.25 with 4799 values"); }, 10));
  bad = test_map();
  bad.info.resolution = 0;
  map_pub.publish(bad);
  EXPECT_TRUE(wait_for([&] { return rec.logged(rec.errors, "at resolution 0 with"); }, 10));
  EXPECT_TRUE(planner->alive());
  // A valid map and the robot's pose: the node's view is the library's on the same grid.
  const Pose at{5.0, 5.0, 0.3};
  publish_robot(tf, at);
  map_pub.publish(test_map());
  std::string answer;
  ASSERT_TRUE(wait_for(
      [&] {
        bool s = false;
        answer = next_view("/explore_ros/next_view", &s);
        return s;
      },
      20))
      << answer;
  explore::PlannerConfig lc = explore::Planner::from_config_file(config, {"planner.policy=unobserved_voxel"}).config();
  lc.episode.budget = 40;  // the node's ~budget
  explore::Planner lib(lc);
  explore::OccupancyGridMap m;
  const nav_msgs::OccupancyGrid g = test_map();
  m.width = 80, m.height = 60, m.resolution = g.info.resolution, m.data = g.data;
  lib.set_belief(m);
  lib.sample_candidates(60, 7);
  const explore::ViewChoice v = lib.next_view(at, 40, lib.config().episode.horizon, 0);
  ASSERT_GE(v.index, 0);
  EXPECT_EQ(answer.substr(0, answer.find(" x ")), "index " + std::to_string(v.index)) << answer;
  // Asked without driving: no goal was published, and asking again gives the same view.
  EXPECT_EQ(rec.goal_count(), 0);
  EXPECT_EQ(next_view("/explore_ros/next_view"), answer);
}

TEST(Ros, WithBeliefTravelThePublishedRouteGoesAroundTheWall) {
  // travel.known: belief: the node prices the candidate by a route on its own belief and publishes it.
  // A wall splits the map but for a gap at the top; the one candidate lies behind it.
  std::ifstream quickstart(std::string(EXPLORE_SOURCE_DIR) + "/configs/quickstart.yaml");
  std::stringstream text;
  text << quickstart.rdbuf() << "\ntravel:\n  cost: geodesic\n  known: belief\n";
  const std::string config = g_tmp + "/belief.yaml";
  explore_test::write_text(config, text.str());
  nav_msgs::OccupancyGrid map = test_map();
  std::fill(map.data.begin(), map.data.end(), 0);
  for (int y = 0; y < 50; ++y) map.data[static_cast<std::size_t>(y) * 80 + 40] = 100;  // x = 10.0 .. 10.25 m
  ros::NodeHandle nh;
  std::mutex m;
  nav_msgs::Path route;
  ros::Subscriber sub = nh.subscribe<nav_msgs::Path>("/explore_ros/route", 1, [&](const nav_msgs::Path::ConstPtr& p) {
    std::lock_guard<std::mutex> l(m);
    route = *p;
  });
  tf2_ros::StaticTransformBroadcaster tf;
  ros::Publisher map_pub = nh.advertise<nav_msgs::OccupancyGrid>("/map", 1, true);
  ros::Publisher cand_pub = nh.advertise<geometry_msgs::PoseArray>("/candidates", 1, true);
  auto planner = node("explore_ros",
                      {"_config:=" + config, "_policy:=unobserved_voxel", "_budget:=60", "_sample_candidates:=false"},
                      "belief_route");
  publish_robot(tf, Pose{5.0, 5.0, 0.0});
  map_pub.publish(map);
  geometry_msgs::PoseArray candidates;
  candidates.header.frame_id = "map";
  geometry_msgs::Pose behind;
  behind.position.x = 15.0, behind.position.y = 5.0, behind.orientation.w = 1.0;
  candidates.poses = {behind};
  cand_pub.publish(candidates);
  ASSERT_TRUE(wait_for(
      [&] {
        std::lock_guard<std::mutex> l(m);
        return !route.poses.empty();
      },
      30));
  std::lock_guard<std::mutex> l(m);
  ASSERT_GT(route.poses.size(), 2u);
  EXPECT_EQ(route.header.frame_id, "map");
  EXPECT_NEAR(route.poses.front().pose.position.x, 5.0, 1e-9);
  EXPECT_NEAR(route.poses.back().pose.position.x, 15.0, 1e-9);
  double length = 0;
  for (std::size_t k = 0; k < route.poses.size(); ++k) {
    const auto& p = route.poses[k].pose.position;
    const int cx = static_cast<int>(std::floor(p.x / 0.25)), cy = static_cast<int>(std::floor(p.y / 0.25));
    EXPECT_FALSE(cx == 40 && cy < 50) << "the route crosses the wall at (" << p.x << ", " << p.y << ")";
    if (k > 0) length += std::hypot(p.x - route.poses[k - 1].pose.position.x, p.y - route.poses[k - 1].pose.position.y);
  }
  EXPECT_GT(length, 2 * std::hypot(5.0, 7.5));  // up to the gap at y = 12.5 m and down again, not 10 m across
}

TEST(Ros, StartStopAndRemappedTopics) {
  Recorder rec;
  const std::string config = map_config();
  // The scan travels on a remapped topic on both sides.
  auto sim = node("explore_ros_sim", {"_config:=" + config, "scan:=laser_front"}, "remap_sim");
  auto planner =
      node("explore_ros", {"_config:=" + config, "_autostart:=false", "_sample_candidates:=false", "scan:=laser_front"},
           "remap_planner");
  ASSERT_TRUE(ros::service::waitForService("/explore_ros/start", ros::Duration(20)));
  wait_for([] { return false; }, 1.5);
  EXPECT_EQ(rec.goal_count(), 0) << "autostart false: no goal before ~start";
  std_srvs::Trigger t;
  ASSERT_TRUE(ros::service::call("/explore_ros/start", t));
  EXPECT_TRUE(t.response.success);
  EXPECT_TRUE(wait_for([&] { return rec.goal_count() >= 1; }, 20)) << "a goal after ~start, through the remapped scan";
  ASSERT_TRUE(ros::service::call("/explore_ros/stop", t));
  wait_for([] { return false; }, 0.5);
  const int stopped = rec.goal_count();
  wait_for([] { return false; }, 1.0);
  EXPECT_EQ(rec.goal_count(), stopped) << "no goal after ~stop";
  EXPECT_TRUE(planner->alive() && sim->alive());
}

/// The benchmark of docs/PERFORMANCE.md, "ROS: map to goal" (scripts/bench-ros.sh runs it; disabled in
/// the suite): on the 2D paper preset (a 500 x 500 map, 300 candidates sampled in its known free space,
/// average_entropy), the time from publishing a new map to receiving the goal it leads to. Each round
/// the robot stands at the last goal and a larger part of the true world is known.
TEST(Ros, DISABLED_BenchmarkMapToGoal) {
  const std::string config = std::string(EXPLORE_SOURCE_DIR) + "/configs/paper2d_block_world.yaml";
  const explore::World truth = explore::load_world(config, 0);
  ros::NodeHandle nh;
  tf2_ros::StaticTransformBroadcaster tf;
  ros::Publisher map_pub = nh.advertise<nav_msgs::OccupancyGrid>("/map", 1, true);
  std::mutex m;
  std::vector<geometry_msgs::PoseStamped> goals;
  ros::Subscriber goal_sub = nh.subscribe<geometry_msgs::PoseStamped>(
      "/move_base_simple/goal", 10, [&](const geometry_msgs::PoseStamped::ConstPtr& g) {
        std::lock_guard<std::mutex> l(m);
        goals.push_back(*g);
      });
  auto planner =
      node("explore_ros", {"_config:=" + config, "_policy:=average_entropy", "_candidates:=300"}, "bench_planner");
  Pose at{250.0, 250.0, 0.0};
  const int rounds = 20;
  std::vector<double> ms;
  for (int r = 0; r < rounds; ++r) {
    publish_robot(tf, at);
    // Known: the true world within a radius that grows with the round; unknown beyond.
    const double radius = 60.0 + 8.0 * r;
    nav_msgs::OccupancyGrid map;
    map.header.frame_id = "map";
    map.info.width = truth.geometry.width, map.info.height = truth.geometry.height;
    map.info.resolution = static_cast<float>(truth.geometry.resolution);
    map.info.origin.orientation.w = 1.0;
    map.data.resize(truth.cells.size());
    for (int y = 0; y < truth.geometry.height; ++y)
      for (int x = 0; x < truth.geometry.width; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * truth.geometry.width + x;
        const bool known = std::hypot(x + 0.5 - 250.0, y + 0.5 - 250.0) < radius;
        map.data[i] = !known ? -1 : truth.cells[i] == explore::CellState::Occupied ? 100 : 0;
      }
    if (r == 0) ros::Duration(1.0).sleep();  // the node's tf listener has the robot
    const std::size_t before = goals.size();
    const auto t0 = Clock::now();
    map_pub.publish(map);
    ASSERT_TRUE(wait_for(
        [&] {
          std::lock_guard<std::mutex> l(m);
          return goals.size() > before;
        },
        30, 0))
        << "round " << r;
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    std::lock_guard<std::mutex> l(m);
    at.x = goals.back().pose.position.x, at.y = goals.back().pose.position.y;
  }
  std::vector<double> sorted = ms;
  std::sort(sorted.begin(), sorted.end());
  std::printf(
      "{\"rounds\": %d, \"candidates\": 300, \"map\": \"500 x 500\", \"median_ms\": %.2f, \"max_ms\": %.2f, "
      "\"first_ms\": %.2f}\n",
      rounds, sorted[sorted.size() / 2], sorted.back(), ms.front());
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  char tmpl[] = "/tmp/explore_ros_test_XXXXXX";
  g_tmp = mkdtemp(tmpl);
  const int port = free_port();
  setenv("ROS_MASTER_URI", ("http://127.0.0.1:" + std::to_string(port)).c_str(), 1);
  setenv("ROS_IP", "127.0.0.1", 1);
  unsetenv("ROS_HOSTNAME");
  setenv("ROS_HOME", g_tmp.c_str(), 1);
  setenv("ROS_LOG_DIR", (g_tmp + "/log").c_str(), 1);
  int rc = 1;
  {
    Process master({"roscore", "-p", std::to_string(port)}, g_tmp + "/roscore.log");
    ros::init(argc, argv, "explore_ros_test", ros::init_options::NoSigintHandler);
    if (!wait_for([] { return ros::master::check(); }, 30)) {
      std::fprintf(stderr, "explore_ros_tests: roscore did not start on port %d (see %s/roscore.log)\n", port,
                   g_tmp.c_str());
      return 1;
    }
    ros::start();
    rc = RUN_ALL_TESTS();
    ros::shutdown();
  }  // roscore stops here
  if (rc == 0 && !std::getenv("EXPLORE_ROS_TEST_KEEP"))
    std::system(("rm -rf '" + g_tmp + "'").c_str());  // logs kept on failure
  return rc;
}
