// The oracle's route model (TSP-path approximation) and GCB planner against brute force.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>

#include "explore/core/rng.h"
#include "explore/episode/episode.h"
#include "explore/oracle/gcb.h"
#include "explore/oracle/route.h"
#include "explore/policy/oracle_policy.h"
#include "explore/world/generators.h"

namespace explore {
namespace {

TEST(Route, ApproximationIsCloseToBruteForceOnSmallSets) {
  Rng rng(5);
  double worst = 1.0;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 2 + static_cast<int>(rng.index(6));  // 2..7 nodes plus the start
    std::vector<std::pair<double, double>> pts(n + 1);
    for (auto& p : pts) p = {rng.uniform(0, 100), rng.uniform(0, 100)};
    const DistanceFn d = [&](int a, int b) { return std::hypot(pts[a].first - pts[b].first, pts[a].second - pts[b].second); };
    std::vector<int> nodes;
    for (int i = 1; i <= n; ++i) nodes.push_back(i);
    const auto route = approximate_path(0, nodes, d);
    std::vector<int> sorted = route;
    std::sort(sorted.begin(), sorted.end());
    ASSERT_EQ(sorted, nodes) << "the route must visit every node once";
    const double approx = path_length(0, route, d), best = brute_force_path_length(0, nodes, d);
    ASSERT_GE(approx, best - 1e-9);
    worst = std::max(worst, approx / best);
  }
  // Cheapest insertion + 2-opt on ≤ 7 random points stays within 25% of optimal (measured worst ≈ 1.1).
  EXPECT_LT(worst, 1.25);
}

TEST(Route, TwoOptNeverLengthensAndFixesACrossing) {
  // Square corners visited in a crossing order from (0,0): 0 -> (1,1) -> (1,0) -> (0,1) is worse than
  // 0 -> (1,0) -> (1,1) -> (0,1).
  const std::vector<std::pair<double, double>> pts = {{0, 0}, {1, 1}, {1, 0}, {0, 1}};
  const DistanceFn d = [&](int a, int b) { return std::hypot(pts[a].first - pts[b].first, pts[a].second - pts[b].second); };
  std::vector<int> route = {1, 2, 3};
  const double before = path_length(0, route, d);
  const double after = two_opt(0, route, d);
  EXPECT_LT(after, before);
  EXPECT_NEAR(after, 3.0, 1e-12);
}

/// A tiny instance: 40 m x 40 m block world, `n` nodes, short laser.
ProblemInstance tiny_instance(std::uint64_t seed, int n) {
  GeneratorConfig g;
  g.name = "block_world";
  g.width = g.height = 40;
  g.block_world.count_min = 3;
  g.block_world.count_max = 5;
  g.block_world.size_min_frac = 0.1;
  g.block_world.size_max_frac = 0.25;
  auto world = std::make_shared<const World>(generate_world(g, seed));
  LaserConfig laser;
  laser.range = 15;
  laser.rays = 24;
  for (std::uint64_t s = 0;; ++s) {
    try {
      return build_instance(world, sample_nodes(*world, n, seed * 1000 + s), laser, "tiny");
    } catch (const std::exception&) {  // node set sees no object: draw another
    }
  }
}

std::size_t coverage_of(const ProblemInstance& inst, const std::vector<int>& nodes) {
  std::vector<std::uint8_t> covered(inst.object_count(), 0);
  for (std::uint32_t id : inst.object_hits[0]) covered[id] = 1;
  std::size_t gain = 0;
  for (int n : nodes)
    for (std::uint32_t id : inst.object_hits[n])
      if (!covered[id]) covered[id] = 1, ++gain;
  return gain;
}

/// Best gain over all ordered sequences of at most `steps` distinct nodes within the budget.
std::size_t brute_force_best(const ProblemInstance& inst, double budget, int steps) {
  std::size_t best = 0;
  std::vector<int> seq;
  std::function<void(int, double)> rec = [&](int cur, double cost) {
    best = std::max(best, coverage_of(inst, seq));
    if (static_cast<int>(seq.size()) == steps) return;
    for (int v = 1; v < static_cast<int>(inst.nodes.size()); ++v) {
      if (std::find(seq.begin(), seq.end(), v) != seq.end()) continue;
      const double c = cost + inst.distance(cur, v);
      if (c > budget) continue;
      seq.push_back(v);
      rec(v, c);
      seq.pop_back();
    }
  };
  rec(0, 0.0);
  return best;
}

TEST(Oracle, GcbReachesMostOfTheOptimumAndNeverBreaksTheBudget) {
  double ratio_sum = 0;
  int counted = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const ProblemInstance inst = tiny_instance(seed, 9);
    const double budget = 30.0;
    const int steps = 3;
    std::vector<std::uint8_t> covered(inst.object_count(), 0), visited(inst.nodes.size(), 0);
    for (std::uint32_t id : inst.object_hits[0]) covered[id] = 1;
    visited[0] = 1;
    const OraclePlan plan = plan_gcb(inst, covered, visited, 0, budget, steps);
    ASSERT_LE(static_cast<int>(plan.route.size()), steps);
    ASSERT_LE(path_length(0, plan.route, [&](int a, int b) { return inst.distance(a, b); }), budget + 1e-9);
    ASSERT_EQ(plan.gain, coverage_of(inst, plan.route)) << "the plan's gain must be what its route covers";
    const std::size_t best = brute_force_best(inst, budget, steps);
    ASSERT_LE(plan.gain, best);
    if (best > 0) {
      ratio_sum += static_cast<double>(plan.gain) / static_cast<double>(best);
      ++counted;
      EXPECT_GE(static_cast<double>(plan.gain), 0.5 * static_cast<double>(best)) << "seed " << seed;
    }
  }
  ASSERT_GT(counted, 5);
  EXPECT_GE(ratio_sum / counted, 0.8) << "GCB should reach a good fraction of the optimum on average";
}

TEST(Oracle, PolicyStaysFeasibleAndBeatsGreedyOnAverage) {
  double oracle_total = 0, greedy_total = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const ProblemInstance inst = tiny_instance(seed, 40);
    EpisodeConfig cfg;
    cfg.budget = 60;
    cfg.horizon = 6;
    for (bool replan : {true, false}) {
      OraclePolicy oracle(replan);
      const auto r = run_episode(inst, oracle, cfg, 1);
      EXPECT_LE(r.cumulative_cost.back(), cfg.budget + 1e-9);
      if (replan) oracle_total += r.cumulative_reward.back();
    }
    auto greedy = make_policy("greedy", {});
    greedy_total += run_episode(inst, *greedy, cfg, 1).cumulative_reward.back();
  }
  EXPECT_GE(oracle_total, greedy_total * 0.98);
}

}  // namespace
}  // namespace explore
