// The episode's cache of information gains between steps (Episode::gain) must give exactly
// evaluate_gain's values at every step, including after belief changes made outside the episode's steps.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <memory>
#include <vector>

#include "explore/core/rng.h"
#include "explore/episode/episode.h"
#include "explore/gain/info_gain.h"
#include "explore/policy/heuristic.h"
#include "explore/world/generator.h"
#include "explore/world/node_set.h"
#include "test_util.h"

namespace {

using explore::EpisodeConfig;
using explore::GainVector;
using explore::ProblemInstance;

ProblemInstance instance_2d(std::uint64_t seed, int nodes) {
  return explore_test::laser_instance("block_world", 120, seed, nodes, 32, 25);
}

/// Bitwise equality of two gain vectors (EXPECT_EQ on doubles would accept -0.0 == 0.0).
::testing::AssertionResult same_bits(const GainVector& a, const GainVector& b) {
  if (std::memcmp(a.data(), b.data(), sizeof(GainVector)) == 0) return ::testing::AssertionSuccess();
  auto f = ::testing::AssertionFailure();
  for (int k = 0; k < explore::kMetricCount; ++k) f << a[k] << " vs " << b[k] << "; ";
  return f;
}

TEST(GainCache, EpisodeGainsMatchAFreshEvaluationAtEveryStep) {
  const ProblemInstance inst = instance_2d(7, 120);
  EpisodeConfig config;
  config.budget = std::numeric_limits<double>::infinity();
  config.horizon = 25;
  explore::Episode ep(inst, config);
  explore::HeuristicPolicy policy(explore::Metric::AverageEntropy, 0.0);
  explore::Rng rng(1);
  std::size_t kept = 0;
  std::vector<int> all(inst.nodes.size());
  for (std::size_t n = 0; n < all.size(); ++n) all[n] = static_cast<int>(n);
  while (ep.step < config.horizon) {
    const auto feasible = ep.feasible_actions();
    if (feasible.empty()) break;
    // Every node (visited or not, feasible or not) against a fresh walk.
    for (int n : all) ASSERT_TRUE(same_bits(ep.gain(n), explore::evaluate_gain(ep.belief, inst.views[n]))) << "node " << n << " step " << ep.step;
    const std::vector<GainVector> before = [&] {
      std::vector<GainVector> g;
      for (int n : all) g.push_back(ep.gain(n));
      return g;
    }();
    ep.apply(policy.select(ep, feasible, rng));
    for (int n : all) kept += std::memcmp(before[n].data(), explore::evaluate_gain(ep.belief, inst.views[n]).data(), sizeof(GainVector)) == 0;
  }
  EXPECT_GT(kept, 0u) << "some views should be untouched by a step (the cache has something to keep)";

  // A belief change outside apply() makes every cached gain stale.
  const explore::NodeView& v = inst.views[1];
  ASSERT_FALSE(v.cells.empty());
  const GainVector old = ep.gain(1);
  for (std::uint32_t c : v.cells.decoded()) ep.belief.set_probability(c, 0.5);
  EXPECT_TRUE(same_bits(ep.gain(1), explore::evaluate_gain(ep.belief, v)));
  EXPECT_FALSE(same_bits(ep.gain(1), old));
}

}  // namespace
