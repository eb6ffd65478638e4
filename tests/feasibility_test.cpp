// Every built-in policy respects the travel budget and never revisits a node, in 2D and in 3D.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>
#include <vector>

#include "explore/episode/episode.h"
#include "explore/episode/instance.h"
#include "explore/policy/policy.h"
#include "explore/world/generator.h"
#include "explore/views.h"
#include "test_util.h"

namespace {

std::vector<explore::ProblemInstance> instances() {
  std::vector<explore::ProblemInstance> out;
  int k = 0;
  for (const char* gen : {"block_world", "parallel_lines", "periphery_blocks"}) {
    explore::GeneratorConfig g(gen);
    g.width = 80;
    g.height = 80;
    auto world = std::make_shared<const explore::World>(explore::generate_world(g, 30 + k));
    explore::LaserConfig laser;
    laser.rays = 24;
    laser.range = 30;
    out.push_back(explore::build_instance(world, explore::sample_nodes(*world, 60, 7 + k), laser, gen));
    ++k;
  }
  // A 3D scene (two boxes on a floor) seen by a small depth camera: the same runner and policies.
  auto scene = explore_test::free_world_3d(60, 60, 40, 0.05);
  explore_test::fill_box(scene, 0, 0, 0, 3, 3, 0.05, explore::CellState::Outside);
  explore_test::fill_box(scene, 1.2, 1.2, 0.05, 1.6, 1.5, 0.7);
  explore_test::fill_box(scene, 1.6, 1.5, 0.05, 1.8, 1.9, 1.1);
  auto world3d = std::make_shared<const explore::World>(std::move(scene));
  explore::CameraConfig camera;
  camera.width = 80, camera.height = 60, camera.fx = camera.fy = 66, camera.cx = 39.5, camera.cy = 29.5,
  camera.stride = 4;
  explore::ViewSamplingConfig views;
  views.radius_min = 0.6, views.radius_max = 1.3, views.height_min = 0.3, views.height_max = 1.5;
  out.push_back(
      explore::build_instance(world3d, explore::sample_nodes(*world3d, 60, 9, std::nullopt, views), camera, "3d"));
  return out;
}

TEST(Feasibility, EveryPolicyStaysWithinBudgetAndVisitsNodesOnce) {
  const auto insts = instances();
  ASSERT_FALSE(explore::PolicyRegistry::default_names().empty());
  int budget_bound = 0;  // runs that stopped before the horizon because nothing was left within budget
  for (const auto& name : explore::PolicyRegistry::default_names()) {
    for (double budget : {15.0, 40.0, 120.0}) {
      explore::EpisodeConfig config;
      config.budget = budget;
      config.horizon = 25;
      for (std::size_t i = 0; i < insts.size(); ++i) {
        const auto& inst = insts[i];
        auto policy = explore::PolicyRegistry().make(name, explore::PolicySettings{});
        ASSERT_NE(policy, nullptr) << name;
        const auto result = explore::run_episode(inst, *policy, config, 1000 + i);
        const std::string where = name + ", budget " + std::to_string(budget) + ", instance " + std::to_string(i);
        ASSERT_EQ(result.cumulative_cost.size(), 25u) << where;
        ASSERT_EQ(result.cumulative_reward.size(), 25u) << where;
        ASSERT_FALSE(result.path.empty());
        EXPECT_EQ(result.path.front(), 0) << where;
        EXPECT_LE(result.path.size(), 26u) << where;
        const std::set<int> unique(result.path.begin(), result.path.end());
        EXPECT_EQ(unique.size(), result.path.size()) << where << ": a node was visited twice";
        double prev = 0, length = 0;
        for (double c : result.cumulative_cost) {
          EXPECT_LE(c, budget + 1e-9) << where;
          EXPECT_GE(c, prev) << where;
          prev = c;
        }
        for (std::size_t t = 1; t < result.path.size(); ++t) {
          ASSERT_GE(result.path[t], 0);
          ASSERT_LT(result.path[t], static_cast<int>(inst.nodes.size()));
          length += inst.distance(result.path[t - 1], result.path[t]);
        }
        EXPECT_NEAR(result.cumulative_cost.back(), length, 1e-9) << where;
        EXPECT_LE(length, budget + 1e-9) << where;
        budget_bound += result.path.size() < 26u;
      }
    }
  }
  EXPECT_GT(budget_bound, 0) << "the budget must stop some runs before the horizon, or the checks above test nothing";
}

TEST(Feasibility, FeasibleActionsAreUnvisitedAndReachable) {
  const auto insts = instances();
  const auto& inst = insts[0];
  explore::EpisodeConfig config;
  config.budget = 30.0;
  config.horizon = 10;
  explore::Episode ep(inst, config);
  auto check = [&] {
    const auto feasible = ep.feasible_actions();
    EXPECT_TRUE(std::is_sorted(feasible.begin(), feasible.end()));
    for (int a = 0; a < static_cast<int>(inst.nodes.size()); ++a) {
      const bool expected = !ep.visited[a] && ep.cost + inst.distance(ep.current(), a) <= config.budget + 1e-12;
      const bool got = std::binary_search(feasible.begin(), feasible.end(), a);
      if (std::abs(ep.cost + inst.distance(ep.current(), a) - config.budget) > 1e-9) {
        EXPECT_EQ(got, expected) << "node " << a;
      }
    }
    return feasible;
  };
  for (int t = 0; t < 10; ++t) {
    const auto feasible = check();
    if (feasible.empty()) break;
    ep.apply(feasible.back());
  }
  EXPECT_LE(ep.cost, config.budget + 1e-9);
}

}  // namespace
