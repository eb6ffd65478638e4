// Coverage and reward normalisation: the reward of an action is ΔF / F(V), the start's coverage counts
// before step 1, so visiting every node gives a total reward of exactly 1 − F(start)/F(V). A greedy run's
// cumulative reward is non-decreasing and within [0, 1].
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "explore/episode/episode.h"
#include "explore/episode/instance.h"
#include "explore/policy/policy.h"
#include "explore/world/generator.h"
#include "explore/views.h"
#include "test_util.h"

namespace {

using explore::EpisodeConfig;
using explore::ProblemInstance;

ProblemInstance make_instance(const std::string& generator, std::uint64_t seed, int nodes) {
  return explore_test::laser_instance(generator, 80, seed, nodes, 32, 30);
}

EpisodeConfig unlimited(int horizon) {
  EpisodeConfig c;
  c.budget = std::numeric_limits<double>::infinity();
  c.horizon = horizon;
  return c;
}

TEST(EpisodeReward, InstanceCoverageBookkeeping) {
  const ProblemInstance inst = make_instance("block_world", 3, 40);
  ASSERT_EQ(inst.nodes.size(), 40u);
  ASSERT_EQ(inst.views.size(), 40u);
  ASSERT_EQ(inst.object_hits.size(), 40u);
  EXPECT_EQ(inst.object_count(), inst.world->count(explore::CellState::Occupied));
  // F(V) = number of distinct object cells that some node's ray ends in.
  std::vector<std::uint32_t> all;
  for (const auto& v : inst.views) all.insert(all.end(), v.hit_cells.begin(), v.hit_cells.end());
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  EXPECT_EQ(inst.coverable, all.size());
  EXPECT_GT(inst.coverable, 0u);
  EXPECT_LE(inst.coverable, inst.object_count());
  // object_hits are dense ids of exactly the hit cells.
  for (std::size_t n = 0; n < inst.nodes.size(); ++n) {
    ASSERT_EQ(inst.object_hits[n].size(), inst.views[n].hit_cells.size());
    for (std::size_t i = 0; i < inst.object_hits[n].size(); ++i)
      EXPECT_EQ(inst.object_cells[inst.object_hits[n][i]], inst.views[n].hit_cells[i]);
  }
}

TEST(EpisodeReward, VisitingAllNodesGivesOneMinusStartShare) {
  for (const char* gen : {"block_world", "parallel_lines", "periphery_blocks"}) {
    const ProblemInstance inst = make_instance(gen, 11, 60);
    const EpisodeConfig config = unlimited(1000);
    explore::Episode ep(inst, config);
    const double start_share = static_cast<double>(ep.coverage.count()) / static_cast<double>(inst.coverable);
    EXPECT_EQ(ep.coverage.count(), inst.object_hits[0].size()) << gen << ": the start is sensed before step 1";
    double total = 0;
    for (int a = 1; a < static_cast<int>(inst.nodes.size()); ++a) {
      const auto feasible = ep.feasible_actions();
      ASSERT_TRUE(std::binary_search(feasible.begin(), feasible.end(), a));
      const double r = ep.apply(a);
      EXPECT_GE(r, 0.0);
      total += r;
    }
    EXPECT_TRUE(ep.feasible_actions().empty());
    EXPECT_EQ(ep.coverage.count(), inst.coverable) << gen;
    EXPECT_NEAR(total, 1.0 - start_share, 1e-12) << gen;
    EXPECT_NEAR(total + start_share, 1.0, 1e-12) << gen;
    EXPECT_EQ(ep.step, static_cast<int>(inst.nodes.size()) - 1);
  }
}

TEST(EpisodeReward, GreedyCumulativeRewardIsMonotoneAndBounded) {
  const auto greedy_name = std::string("greedy");
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const ProblemInstance inst = make_instance("block_world", seed, 50);
    const EpisodeConfig config = unlimited(20);
    auto policy = explore::PolicyRegistry().make(greedy_name, explore::PolicySettings{});
    const auto result = explore::run_episode(inst, *policy, config, 42);
    ASSERT_EQ(result.cumulative_reward.size(), 20u);
    double prev = 0.0;
    for (double r : result.cumulative_reward) {
      EXPECT_GE(r, prev);
      EXPECT_GE(r, 0.0);
      EXPECT_LE(r, 1.0 + 1e-12);
      prev = r;
    }
    // The final value is at most what the start leaves to gain.
    const double start_share = static_cast<double>(inst.object_hits[0].size()) / static_cast<double>(inst.coverable);
    EXPECT_LE(result.cumulative_reward.back(), 1.0 - start_share + 1e-12);
    // Greedy's first step takes the largest marginal coverage there is.
    explore::Episode ep(inst, config);
    std::size_t best = 0;
    for (int a = 1; a < static_cast<int>(inst.nodes.size()); ++a) best = std::max(best, ep.coverage.marginal(a));
    EXPECT_NEAR(result.cumulative_reward[0], static_cast<double>(best) / static_cast<double>(inst.coverable), 1e-12);
    EXPECT_GT(result.cumulative_reward.back(), 0.0);
  }
}

TEST(EpisodeReward, RewardsOfAStepSumToTheCumulativeCurve) {
  // Replaying a run's path with Episode::apply reproduces its cumulative rewards.
  const ProblemInstance inst = make_instance("periphery_blocks", 8, 50);
  const EpisodeConfig config = unlimited(15);
  auto policy = explore::PolicyRegistry().make("random", explore::PolicySettings{});
  const auto result = explore::run_episode(inst, *policy, config, 5);
  ASSERT_EQ(result.path.size(), 16u);
  explore::Episode ep(inst, config);
  double total = 0;
  for (std::size_t t = 1; t < result.path.size(); ++t) {
    total += ep.apply(result.path[t]);
    EXPECT_NEAR(result.cumulative_reward[t - 1], total, 1e-12);
  }
}

}  // namespace
