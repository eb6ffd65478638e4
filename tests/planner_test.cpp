// The online planner (include/explore/planner.h): driven by simulated scans on an imported map, it
// chooses exactly the views `explore eval --episodes` records; its inputs are checked.
#include "explore/planner.h"
#include "explore/model.h"
#include "explore/version.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "explore/error.h"
#include "explore/eval/evaluate.h"
#include "explore/experiment/config_tree.h"
#include "explore/experiment/experiment.h"
#include "explore/learn/learned_policy.h"
#include "explore/simulation.h"
#include "explore/experiment/standard_policies.h"
#include "test_util.h"

namespace {

using explore::Planner;
using explore::Pose;
using explore_test::expect_input_error;
using explore_test::read_jsonl;
using explore_test::read_text;
using explore_test::run_explore;
using explore_test::TempDir;
using explore_test::write_text;

std::string map_config(const std::string& map) {
  return "seed: 11\nbudget: 30\nhorizon: 6\nnodes: 40\nsensor:\n  range: 6\n  rays: 48\n  fov_deg: 120\n"
         "world:\n  maps: ['" +
         map + "']\n  resolution: 0.2\neval:\n  node_sets: 2\n  snapshot_steps: [1]\n";
}

Pose pose_of(const nlohmann::json& v) { return Pose{v[0].get<double>(), v[1].get<double>(), v[2].get<double>()}; }

/// The planner at the start of episode `e` of an episodes.jsonl: the config's planner with the episode's
/// policy and seed (random draws the same numbers), its node set as the candidates, the start node
/// visited and scanned in `world`.
Planner planner_at_start(const std::string& config_path, const nlohmann::json& e, const explore::World& world) {
  Planner planner = Planner::from_config_file(config_path, {"planner.policy=" + e["policy"].get<std::string>()});
  explore::PlannerConfig config = planner.config();
  config.seed = e["seed"].get<std::uint64_t>();
  planner = Planner(config);
  std::vector<Pose> nodes;
  for (const auto& n : e["nodes"]) nodes.push_back(pose_of(n));
  planner.set_candidates(nodes);
  planner.mark_visited(0);
  planner.integrate(explore::simulate_laser_scan(world, nodes[0], config.sensor.laser), nodes[0]);
  return planner;
}

TEST(Version, TheLibraryReportsTheVersionOfItsHeadersAndTheCli) {
  EXPECT_STREQ(explore::library_version(), EXPLORE_VERSION_STRING);
  EXPECT_STREQ(explore::library_version(), EXPLORE_VERSION);  // the build's version, which results.json records
  EXPECT_EQ(std::to_string(EXPLORE_VERSION_MAJOR) + "." + std::to_string(EXPLORE_VERSION_MINOR) + "." +
                std::to_string(EXPLORE_VERSION_PATCH),
            EXPLORE_VERSION_STRING);
}

TEST(Planner, DrivenByScansOnAMapChoosesExactlyTheViewsEvalRecords) {
  TempDir dir("planner_eval");
  explore_test::write_floor_plan(dir.file("plan.pgm"));
  // Straight-line travel, as the online planner measures it without belief travel (an imported map's
  // default is geodesic travel on the belief).
  write_text(dir.file("map.yaml"), map_config(dir.file("plan.pgm")) + "travel: {cost: euclidean}\n");
  // A small learned model, trained on generated worlds with the same budget and horizon.
  write_text(dir.file("train.yaml"),
             "seed: 11\nbudget: 30\nhorizon: 6\nnodes: 40\nsensor:\n  range: 6\n  rays: 48\n  fov_deg: 120\n"
             "world:\n  generator: block_world\n  width: 60\n  height: 50\n  resolution: 0.2\n"
             "train:\n  iterations: 2\n  points_per_iteration: 20\n  worlds: 2\n  node_sets: 2\n"
             "  validation_worlds: 1\n  validation_node_sets: 2\n");
  ASSERT_EQ(run_explore(dir, "train --config '" + dir.file("train.yaml") + "' --out '" + dir.file("t") + "'"), 0)
      << read_text(dir.file("err.txt"));
  const std::string model = "explore:" + dir.file("t") + "/model.bin";
  const std::string run = dir.file("run");
  ASSERT_EQ(run_explore(dir, "eval --config '" + dir.file("map.yaml") + "' --episodes --out '" + run +
                                 "' --set \"policies=[average_entropy,unobserved_voxel,proximity_count,random," +
                                 model + "]\""),
            0)
      << read_text(dir.file("err.txt"));

  // The simulated robot's world: the map itself, as eval loads it.
  explore::ConfigTree tree = explore::ConfigTree::from_file(dir.file("map.yaml"));
  const explore::ExperimentConfig experiment = explore::read_experiment(tree, explore::standard_policies());
  const explore::World world = explore::build_world(experiment, 0);
  ASSERT_GT(world.count(explore::CellState::Outside), 0u) << "the map must have outside cells";
  const double budget = experiment.episode.budget;
  const int horizon = experiment.episode.horizon;

  const auto episodes = read_jsonl(run + "/episodes.jsonl");
  ASSERT_EQ(episodes.size(), 2u * 5u);
  int moves = 0;
  for (const auto& e : episodes) {
    const std::string policy = e["policy"].get<std::string>();
    Planner planner = planner_at_start(dir.file("map.yaml"), e, world);
    const explore::PlannerConfig& config = planner.config();
    const std::vector<Pose>& nodes = planner.candidates();
    Pose at = nodes[0];
    std::vector<int> path = {0};
    double travelled = 0;
    for (int t = 1; t <= horizon; ++t) {
      const explore::ViewChoice choice = planner.next_view(at, budget - travelled, horizon - t + 1, travelled);
      if (choice.index < 0) break;
      ASSERT_EQ(choice.feasible[static_cast<std::size_t>(choice.index)], 1);
      for (std::size_t i = 0; i < nodes.size() && policy != "random"; ++i) {  // the chosen view scores highest
        if (choice.feasible[i]) {
          EXPECT_LE(choice.scores[i], choice.scores[static_cast<std::size_t>(choice.index)]);
        }
      }
      travelled += explore::distance(at, choice.pose);
      at = choice.pose;
      path.push_back(choice.index);
      planner.integrate(explore::simulate_laser_scan(world, at, config.sensor.laser), at);
      ++moves;
    }
    std::vector<int> recorded;
    for (const auto& n : e["path"]) recorded.push_back(n.get<int>());
    EXPECT_EQ(path, recorded) << policy << " on instance " << e["instance"];
  }
  EXPECT_GT(moves, 20);
}

TEST(Planner, WithBeliefTravelChoosesTheViewsAndPlansTheRoutesEvalRecords) {
  // travel.known: belief: the planner prices every candidate by its route on the planner's own belief,
  // as `explore eval` does. Eval's robot also learns the walls it bumps into on its way (a contact the
  // planner is not told of), so each episode is compared up to the first step whose driven route is not
  // the route planned: until then both decide on the same belief, budget and costs.
  TempDir dir("planner_belief");
  explore_test::write_floor_plan(dir.file("plan.pgm"));
  write_text(dir.file("map.yaml"), map_config(dir.file("plan.pgm")) + "travel:\n  cost: geodesic\n  known: belief\n");
  const std::string run = dir.file("run");
  ASSERT_EQ(run_explore(dir, "eval --config '" + dir.file("map.yaml") + "' --episodes --out '" + run +
                                 "' --set \"policies=[average_entropy,unobserved_voxel,proximity_count,random]\""),
            0)
      << read_text(dir.file("err.txt"));
  explore::ConfigTree tree = explore::ConfigTree::from_file(dir.file("map.yaml"));
  const explore::ExperimentConfig experiment = explore::read_experiment(tree, explore::standard_policies());
  const explore::World world = explore::build_world(experiment, 0);
  const double budget = experiment.episode.budget;
  const int horizon = experiment.episode.horizon;
  int compared = 0, detours = 0;
  for (const auto& e : read_jsonl(run + "/episodes.jsonl")) {
    const std::string policy = e["policy"].get<std::string>();
    Planner planner = planner_at_start(dir.file("map.yaml"), e, world);
    const explore::PlannerConfig& config = planner.config();
    ASSERT_EQ(config.episode.travel_known, explore::TravelKnown::Belief);
    Pose at = planner.candidates()[0];
    const auto& path = e["path"];
    const auto& routes = e["routes"];
    double travelled = 0;
    for (std::size_t t = 1; t < path.size(); ++t) {
      const explore::ViewChoice choice =
          planner.next_view(at, budget - travelled, horizon - static_cast<int>(t) + 1, travelled);
      ASSERT_EQ(choice.index, path[t].get<int>()) << policy << ", instance " << e["instance"] << ", step " << t;
      ++compared;
      // The route: from the robot to the view, through cells the belief does not hold occupied.
      ASSERT_GE(choice.route.size(), 2u);
      EXPECT_EQ(choice.route.front().x, at.x);
      EXPECT_EQ(choice.route.back().x, choice.pose.x);
      for (std::size_t k = 1; k + 1 < choice.route.size(); ++k) {
        int cx, cy;
        ASSERT_TRUE(planner.belief().geometry().cell_of(choice.route[k].x, choice.route[k].y, cx, cy));
        EXPECT_NE(planner.belief().classify(planner.belief().geometry().index(cx, cy)), explore::BeliefClass::Occupied);
      }
      const auto& driven = routes[t - 1];
      bool same = driven.size() == choice.route.size();
      for (std::size_t k = 0; same && k < driven.size(); ++k)
        same = driven[k][0].get<double>() == choice.route[k].x && driven[k][1].get<double>() == choice.route[k].y;
      if (!same) {  // eval's robot met a wall on its way and replanned: its belief is no longer ours
        ++detours;
        break;
      }
      travelled = e["cumulative_cost"][t - 1].get<double>();
      at = choice.pose;
      planner.integrate(explore::simulate_laser_scan(world, at, config.sensor.laser), at);
    }
  }
  EXPECT_GT(compared, 20);  // 30 of the 8 episodes' decisions, 6 episodes ending in a detour, when written
  EXPECT_LT(detours, compared);
}

TEST(Planner, ReportsEveryCandidatesMetricsAndScores) {
  explore::PlannerConfig c;
  c.grid.width = 40;
  c.grid.height = 30;
  c.grid.resolution = 0.25;
  c.sensor.laser.range = 5;
  c.episode.budget = 20;
  c.episode.horizon = 4;
  c.policy = "unobserved_voxel";
  Planner planner(c);
  const std::vector<Pose> candidates = {{2, 2, 0}, {8, 5, 1.5}, {9.5, 7, 3.0}, {3, 6, -1}};
  planner.set_candidates(candidates);
  explore::LaserScan scan;
  for (int i = 0; i < 8; ++i) scan.angles.push_back(-0.7 + 0.2 * i), scan.ranges.push_back(i == 3 ? 2.0 : INFINITY);
  planner.integrate(scan, candidates[0]);
  planner.mark_visited(0);
  const explore::ViewChoice a = planner.next_view(candidates[0], 20, 4);
  ASSERT_EQ(a.metrics.size(), 4u);
  const std::vector<std::string> names = explore::metric_names();
  ASSERT_EQ(a.metrics[0].size(), names.size()) << "one value per named metric";
  EXPECT_EQ(names[static_cast<int>(explore::Metric::UnobservedVoxel)], "unobserved_voxel");
  EXPECT_EQ(names.front(), "average_entropy");
  EXPECT_EQ(a.feasible, (std::vector<std::uint8_t>{0, 1, 1, 1}));
  EXPECT_TRUE(std::isnan(a.scores[0]));
  for (int i = 1; i < 4; ++i) {
    EXPECT_GT(a.metrics[i][static_cast<int>(explore::Metric::UnobservedVoxel)], 0.0);
    EXPECT_FALSE(std::isnan(a.scores[i]));
  }
  // The belief is the one the scan built: the returned ray's end cell is occupied evidence.
  const Pose& p = candidates[0];
  const double angle = p.heading + scan.angles[3];
  int cx, cy;
  ASSERT_TRUE(c.grid.cell_of(p.x + 2.0001 * std::cos(angle), p.y + 2.0001 * std::sin(angle), cx, cy));
  EXPECT_GT(planner.belief().probability(c.grid.index(cx, cy)), 0.5);
  // The chosen view is visited; a budget that reaches nothing ends the episode.
  const explore::ViewChoice b = planner.next_view(a.pose, 0.01, 3);
  EXPECT_EQ(b.index, -1);
  EXPECT_EQ(planner.visited()[static_cast<std::size_t>(a.index)], 1);
}

// A hand-made PlannerConfig runs a learned policy once the learn component's family is handed in, and
// from_config_file hands it in itself: both choose the same view.
TEST(Planner, RunsALearnedPolicyFromItsPlugin) {
  const std::string config = std::string(EXPLORE_SOURCE_DIR) + "/configs/quickstart.yaml";
  const std::string model = "explore:" + std::string(EXPLORE_SOURCE_DIR) + "/models/paper2d_periphery_blocks.bin";
  Planner from_file = Planner::from_config_file(config, {"planner.policy=" + model});
  explore::PlannerConfig c = from_file.config();
  ASSERT_EQ(c.policy_plugins.size(), 2u) << "learned_policies() and callback_policies()";
  c.policy_plugins = {explore::learned_policies()};
  Planner by_hand(c);
  const std::vector<Pose> candidates = explore::sample_nodes(explore::load_world(config), 40, 3);
  for (Planner* p : {&from_file, &by_hand}) {
    p->set_candidates(candidates);
    p->integrate(explore::simulate_laser_scan(explore::load_world(config), candidates[0], c.sensor.laser),
                 candidates[0]);
    p->mark_visited(0);
  }
  const explore::ViewChoice a = from_file.next_view(candidates[0], c.episode.budget, c.episode.horizon);
  const explore::ViewChoice b = by_hand.next_view(candidates[0], c.episode.budget, c.episode.horizon);
  ASSERT_GE(a.index, 0);
  EXPECT_EQ(a.index, b.index);
  EXPECT_EQ(a.policy, model);
  for (std::size_t i = 0; i < a.scores.size(); ++i) {
    if (std::isnan(a.scores[i])) continue;
    EXPECT_EQ(a.scores[i], b.scores[i]) << "candidate " << i;
  }
}

TEST(Planner, SetBeliefReadsRosOccupancyGrids) {
  explore::PlannerConfig c;
  c.grid.width = 4;
  c.grid.height = 3;
  Planner planner(c);
  explore::OccupancyGridMap map;
  map.width = 5, map.height = 2, map.resolution = 0.5, map.origin_x = -1, map.origin_y = 2;
  map.data = {-1, 0, 100, 50, 20, 0, 0, 0, 0, 0};
  planner.set_belief(map);  // another grid: the planner re-bases on it
  const explore::EvidenceGrid& b = planner.belief();
  EXPECT_EQ(b.geometry().width, 5);
  EXPECT_DOUBLE_EQ(b.geometry().origin_x, -1.0);
  EXPECT_NEAR(b.probability(0), c.episode.belief.prior, 1e-6);
  EXPECT_NEAR(b.probability(1), c.episode.belief.clamp_min, 1e-6);
  EXPECT_NEAR(b.probability(2), c.episode.belief.clamp_max, 1e-6);
  EXPECT_NEAR(b.probability(3), 0.5, 1e-6);
  EXPECT_EQ(b.classify(4), explore::BeliefClass::Unknown);  // 20 % is between free_below and occupied_above
  EXPECT_EQ(b.classify(5), explore::BeliefClass::Free);
  // Candidates are drawn in the known free cells only.
  for (const Pose& pose : planner.sample_candidates(10, 3)) {
    int cx, cy;
    ASSERT_TRUE(b.geometry().cell_of(pose.x, pose.y, cx, cy));
    EXPECT_EQ(b.classify(b.geometry().index(cx, cy)), explore::BeliefClass::Free);
  }
}

TEST(Planner, ReadsTheShippedConfigurations) {
  // A preset with a train section and every policy: the planner takes its grid, budget and horizon.
  const Planner p = Planner::from_config_file(std::string(EXPLORE_SOURCE_DIR) + "/configs/quickstart.yaml",
                                              {"planner.policy=proximity_count"});
  EXPECT_EQ(p.config().grid.width, 200);
  EXPECT_EQ(p.config().episode.horizon, 20);
  EXPECT_EQ(p.config().policy, "proximity_count");
  EXPECT_TRUE(p.config().outside.empty());
  expect_input_error(
      [] {
        Planner::from_config_file(std::string(EXPLORE_SOURCE_DIR) + "/configs/quickstart.yaml",
                                  {"planner.policy=oracle"});
      },
      "ground truth");
  expect_input_error(
      [] {
        Planner::from_config_file(std::string(EXPLORE_SOURCE_DIR) + "/configs/quickstart.yaml",
                                  {"travel.cost=geodesic"});
      },
      "travel.cost");
}

TEST(Planner, RefusesBadInputWithTheFieldNamed) {
  explore::PlannerConfig c;
  c.grid.width = 10, c.grid.height = 10;
  expect_input_error(
      [&] {
        auto d = c;
        d.policy = "oracle";
        Planner p(d);
      },
      "ground truth");
  expect_input_error(
      [&] {
        auto d = c;
        d.policy = "nope";
        Planner p(d);
      },
      "unknown policy 'nope'");
  expect_input_error(
      [&] {
        auto d = c;
        d.policy = "explore:/no/such/model.bin";
        d.policy_plugins = {explore::learned_policies()};
        Planner p(d);
      },
      "/no/such/model.bin");
  // Without the learn component's family the name is refused with where the family comes from.
  expect_input_error(
      [&] {
        auto d = c;
        d.policy = "explore:" + std::string(EXPLORE_SOURCE_DIR) + "/models/paper2d_periphery_blocks.bin";
        Planner p(d);
      },
      "explore::learned_policies()");
  expect_input_error(
      [&] {
        auto d = c;
        d.policy_plugins = {explore::learned_policies(), nullptr};
        Planner p(d);
      },
      "policy_plugins: entry 1 is null");
  expect_input_error(
      [&] {
        auto d = c;
        d.policy_plugins = {explore::learned_policies(), explore::learned_policies()};
        Planner p(d);
      },
      "policy_plugins: explore: is given twice");
  expect_input_error(
      [&] {
        auto d = c;
        d.grid.resolution = 0;
        Planner p(d);
      },
      "grid.resolution");
  expect_input_error(
      [&] {
        auto d = c;
        d.outside.assign(7, 0);
        Planner p(d);
      },
      "outside");
  expect_input_error(
      [&] {
        auto d = c;
        d.sensor = explore::CameraConfig{};
        Planner p(d);
      },
      "sensor.type");
  Planner p(c);
  expect_input_error([&] { p.next_view(Pose{}, 10, 1); }, "candidates: none set");
  p.set_candidates({{1, 1, 0}, {5, 5, 0}});
  expect_input_error([&] { p.next_view(Pose{}, 10, 0); }, "steps_left");
  expect_input_error([&] { p.next_view(Pose{}, -1, 1); }, "budget_left");
  expect_input_error([&] { p.next_view(Pose{}, 1e9, 1); }, "budget_left");
  expect_input_error([&] { p.next_view(Pose{}, 100, 1, 5); }, "travelled");
  expect_input_error([&] { p.mark_visited(2); }, "no candidate 2");
  expect_input_error([&] { p.set_candidates({}); }, "at least one");
  expect_input_error([&] { p.set_candidates({{NAN, 0, 0}}); }, "pose 0 is not finite");
  expect_input_error([&] { p.integrate(explore::LaserScan{{0.0, 0.1}, {1.0}}, Pose{}); }, "scan.ranges");
  expect_input_error([&] { p.integrate(explore::DepthImage{}, Pose{}); }, "3D planner");
  explore::OccupancyGridMap bad;
  bad.width = 2, bad.height = 2, bad.data = {0, 0, 0};
  expect_input_error([&] { p.set_belief(bad); }, "map.data");
  bad.data = {0, 0, 0, 101};
  const explore::GridGeometry before = p.config().grid;
  expect_input_error([&] { p.set_belief(bad); }, "cell 3 is 101");
  EXPECT_TRUE(p.config().grid.same_placement(before)) << "a refused map must not re-base the planner";
  EXPECT_EQ(p.belief().geometry().width, before.width);
  expect_input_error([&] { Planner::from_config_file("/no/such/config.yaml"); }, "/no/such/config.yaml");
  // Belief travel routes from cell to cell: the robot and the candidates must lie in the grid.
  auto b = c;
  b.grid.resolution = 1.0;  // 10 x 10 m from the origin
  b.episode.travel_known = explore::TravelKnown::Belief;
  Planner on_belief(b);
  expect_input_error([&] { on_belief.set_candidates({{1, 1, 0}, {12, 1, 0}}); }, "pose 1 lies outside the grid");
  on_belief.set_candidates({{1, 1, 0}, {5, 5, 0}});
  expect_input_error([&] { on_belief.next_view(Pose{-3, 1, 0}, 10, 1); }, "current_pose: outside the grid");
  const explore::ViewChoice open_room = on_belief.next_view(Pose{1, 1, 0}, 100, 1);  // all unknown: open
  ASSERT_GE(open_room.index, 0);
  EXPECT_EQ(open_room.route.front().x, 1.0);
  EXPECT_EQ(open_room.route.back().x, open_room.pose.x);
}

TEST(Planner, AFootprintLeavesTheBandItStandsInAndNeverChoosesACandidateNearAWall) {
  // A 10 x 10 m map of 1 m cells, unknown but for an occupied cell at (2, 1) beside the robot at (1, 1):
  // with travel.inflation = 2.5 m the robot's cell and all its neighbours are closed, yet it drives out
  // (through the band's traversable cells within 2.5 m of it) and, once out, never enters the band
  // again; a candidate within 2.5 m of the wall cell cannot be reached.
  explore::PlannerConfig c;
  c.grid.width = c.grid.height = 10;
  c.grid.resolution = 1.0;
  c.episode.budget = 100, c.episode.horizon = 5;
  c.episode.travel_known = explore::TravelKnown::Belief;
  c.episode.travel_inflation = 2.5;
  Planner planner(c);
  explore::OccupancyGridMap map;
  map.width = map.height = 10;
  map.resolution = 1.0;
  map.data.assign(100, -1);
  map.data[1 * 10 + 2] = 100;
  planner.set_belief(map);
  planner.set_candidates({{4.5, 1.5, 0}, {8.5, 8.5, 0}});  // (4, 1): 2 m from the wall cell, 3 m from the robot
  const explore::ViewChoice v = planner.next_view(Pose{1.5, 1.5, 0}, 100, 5);
  ASSERT_EQ(v.index, 1);
  EXPECT_FALSE(v.feasible[0]);
  ASSERT_GE(v.route.size(), 3u);
  bool out = false;
  for (std::size_t k = 1; k + 1 < v.route.size(); ++k) {
    const bool clear = std::hypot(std::floor(v.route[k].x) - 2, std::floor(v.route[k].y) - 1) > 2.5;
    EXPECT_TRUE(clear || !out) << "route point " << k << " is back in the band";
    out |= clear;
  }
  EXPECT_TRUE(out);
  explore::PlannerConfig straight = c;
  straight.episode.travel_known = explore::TravelKnown::Truth;
  expect_input_error([&] { Planner p(straight); }, "a footprint needs travel.known: belief");
}

/// A 2 x 2 x 1 m room of 5 cm voxels with a wall at x = 1.5 m.
explore::World wall_room() {
  explore::World world = explore_test::free_world_3d(40, 40, 20, 0.05);
  for (int z = 0; z < 20; ++z)
    for (int y = 0; y < 40; ++y) world.cells[world.geometry.index(30, y, z)] = explore::CellState::Occupied;
  return world;
}

/// A 3D planner for `world`'s grid with a small camera, B = 5 m, T = 3.
explore::PlannerConfig camera_planner(const explore::World& world, const explore::CameraConfig& cam) {
  explore::PlannerConfig c;
  c.grid = world.geometry;
  c.sensor = cam;
  c.episode.budget = 5, c.episode.horizon = 3;
  return c;
}

TEST(Planner, IntegratesDepthImagesIn3D) {
  // A small camera at x = 1.2 m looks at the wall.
  const explore::World world = wall_room();
  explore::CameraConfig cam;
  cam.width = 64, cam.height = 48, cam.fx = cam.fy = 50, cam.cx = 31.5, cam.cy = 23.5, cam.stride = 4;
  cam.min_range = 0.2, cam.max_range = 3.0;
  explore::PlannerConfig c = camera_planner(world, cam);
  c.policy = "occlusion_aware";
  Planner planner(c);
  const Pose eye{1.2, 1.0, 0.0, 0.5};
  planner.integrate(explore::render_depth_image(world, eye, cam), eye);
  const auto& g = planner.belief().geometry();
  // The wall's voxel straight ahead is occupied evidence, the air before it free evidence.
  EXPECT_GT(planner.belief().probability(g.index(30, 20, 10)), 0.5);
  EXPECT_LT(planner.belief().probability(g.index(26, 20, 10)), 0.5);
  EXPECT_EQ(planner.belief().probability(g.index(10, 20, 10)),
            static_cast<float>(c.episode.belief.prior));  // behind the camera
  // A view into the unseen half of the room sees cells of higher entropy on average than one facing the
  // wall it has just seen.
  planner.set_candidates({{1.2, 1.0, 3.14159, 0.5}, {1.25, 1.0, 0.0, 0.5}});
  const explore::ViewChoice v = planner.next_view(eye, 5, 3);
  ASSERT_GE(v.index, 0);
  EXPECT_GT(v.metrics[0][static_cast<int>(explore::Metric::AverageEntropy)],
            v.metrics[1][static_cast<int>(explore::Metric::AverageEntropy)]);
  expect_input_error([&] { planner.integrate(explore::DepthImage{}, eye); }, "depth: image of 0 x 0");
  explore::PlannerConfig flat;
  flat.grid.width = flat.grid.height = 10;
  expect_input_error([&] { Planner(flat).integrate(explore::PointCloud{}, eye); },
                     "cloud: a point cloud needs a 3D planner");
  expect_input_error([&] { planner.integrate(explore::LaserScan{}, eye); }, "2D planner");
}

TEST(Planner, IntegratesPointCloudsLikeTheDepthImageTheyCameFrom) {
  // The room of IntegratesDepthImagesIn3D; the same image integrated as a depth image (every pixel a
  // ray: stride 1) and as its point cloud in the body frame mark the same voxels.
  const explore::World world = wall_room();
  explore::CameraConfig cam;
  cam.width = 32, cam.height = 24, cam.fx = cam.fy = 25, cam.cx = 15.5, cam.cy = 11.5, cam.stride = 1;
  cam.min_range = 0.2, cam.max_range = 3.0;
  explore::PlannerConfig c = camera_planner(world, cam);
  Planner from_image(c), from_cloud(c);
  const Pose eye{1.2, 1.0, 0.1, 0.5, 0.2};
  const explore::DepthImage image = explore::render_depth_image(world, eye, cam);
  from_image.integrate(image, eye);
  explore::PointCloud cloud;
  for (int v = 0; v < cam.height; ++v)
    for (int u = 0; u < cam.width; ++u) {
      const double z = image.at(u, v);
      if (z > 0) cloud.points.push_back({z, -(u - cam.cx) / cam.fx * z, -(v - cam.cy) / cam.fy * z});
    }
  ASSERT_GT(cloud.points.size(), 500u);
  cloud.points.push_back({std::nan(""), 0, 0});  // skipped
  cloud.points.push_back({0.05, 0, 0});          // nearer than min_range: skipped
  from_cloud.integrate(cloud, eye);
  std::size_t differ = 0, hits = 0;
  for (std::uint32_t i = 0; i < world.geometry.size(); ++i) {
    const bool a = from_image.belief().probability(i) > 0.5, b = from_cloud.belief().probability(i) > 0.5;
    hits += a;
    differ += a != b || (from_image.belief().probability(i) < 0.5) != (from_cloud.belief().probability(i) < 0.5);
  }
  EXPECT_GT(hits, 50u);
  EXPECT_LE(differ, hits / 100) << "of " << hits
                                << " hit voxels";  // (0 here; rounding at voxel boundaries could differ)
  // A point beyond max_range clears its ray to max_range and hits nothing.
  c.grid.width = 100;
  Planner far(c);
  far.integrate(explore::PointCloud{{{4.0, 0.0, 0.0}}}, Pose{0.1, 1.0, 0.0, 0.5});
  const auto& g = far.belief().geometry();
  EXPECT_LT(far.belief().probability(g.index(50, 20, 10)), 0.5);  // 2.5 m ahead: seen free
  EXPECT_EQ(far.belief().probability(g.index(70, 20, 10)),
            static_cast<float>(c.episode.belief.prior));  // 3.5 m: unseen
}

}  // namespace
