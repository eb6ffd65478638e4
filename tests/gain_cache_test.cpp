// The episode's cache of information gains between steps (Episode::gain) must give exactly
// evaluate_gain's values at every step, including after belief changes made outside the episode's steps;
// the one-metric walks of a heuristic's decision (evaluate_metric, Episode::gain(n, metric)) too.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <memory>
#include <vector>

#include "explore/core/rng.h"
#include "explore/episode/episode.h"
#include "explore/gain/info_gain.h"
#include "explore/policy/heuristic.h"
#include "explore/sensor/camera.h"
#include "explore/world/generator.h"
#include "explore/views.h"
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
    for (int n : all)
      ASSERT_TRUE(same_bits(ep.gain(n), explore::evaluate_gain(ep.belief, inst.views[n])))
          << "node " << n << " step " << ep.step;
    const std::vector<GainVector> before = [&] {
      std::vector<GainVector> g;
      for (int n : all) g.push_back(ep.gain(n));
      return g;
    }();
    ep.apply(policy.select(ep, feasible, rng));
    for (int n : all)
      kept += std::memcmp(before[n].data(), explore::evaluate_gain(ep.belief, inst.views[n]).data(),
                          sizeof(GainVector)) == 0;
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

/// evaluate_metric(belief, view, k) against evaluate_gain(belief, view)[k], bit for bit, every metric.
::testing::AssertionResult each_metric_alone_matches(const explore::EvidenceGrid& belief,
                                                     const explore::NodeView& view) {
  const GainVector all = explore::evaluate_gain(belief, view);
  for (int k = 0; k < explore::kMetricCount; ++k) {
    const double one = explore::evaluate_metric(belief, view, k);
    if (std::memcmp(&one, &all[static_cast<std::size_t>(k)], sizeof(double)) != 0)
      return ::testing::AssertionFailure()
             << explore::metric_name(k) << ": " << one << " alone, " << all[k] << " in the fused walk";
  }
  return ::testing::AssertionSuccess();
}

TEST(GainCache, OneMetricWalksMatchTheFusedWalkAndShareItsCache) {
  const ProblemInstance inst = instance_2d(11, 80);
  EpisodeConfig config;
  config.budget = std::numeric_limits<double>::infinity();
  config.horizon = 15;
  explore::Episode ep(inst, config);
  explore::HeuristicPolicy policy(explore::Metric::UnobservedVoxel, 0.0);
  explore::Rng rng(3);
  while (ep.step < config.horizon) {
    const auto feasible = ep.feasible_actions();
    if (feasible.empty()) break;
    for (std::size_t n = 0; n < inst.nodes.size(); ++n) {
      ASSERT_TRUE(each_metric_alone_matches(ep.belief, inst.views[n])) << "node " << n << " step " << ep.step;
      // One metric first (a heuristic's walk), then another, then the whole vector (the learned
      // policy's features) out of the same cache: each equals a fresh fused walk.
      const GainVector fresh = explore::evaluate_gain(ep.belief, inst.views[n]);
      const int first = static_cast<int>((n + static_cast<std::size_t>(ep.step)) % explore::kMetricCount);
      const int second = (first + 3) % explore::kMetricCount;
      EXPECT_EQ(ep.gain(static_cast<int>(n), first), fresh[first]);
      EXPECT_EQ(ep.gain(static_cast<int>(n), second), fresh[second]);
      if (n % 2 == 0) {
        ASSERT_TRUE(same_bits(ep.gain(static_cast<int>(n)), fresh)) << "node " << n << " step " << ep.step;
      }
    }
    ep.apply(policy.select(ep, feasible, rng));
  }
  EXPECT_GE(ep.step, 5);
  EXPECT_THROW(ep.gain(0, -1), std::out_of_range);
  EXPECT_THROW(ep.gain(0, explore::kMetricCount), std::out_of_range);
  EXPECT_THROW(explore::evaluate_metric(ep.belief, inst.views[0], explore::kMetricCount), std::out_of_range);
}

TEST(GainCache, OneMetricWalksMatchTheFusedWalkIn3d) {
  // A room with a table and a wall; a depth camera's views from three poses, and a belief after one.
  explore::World world = explore_test::free_world_3d(40, 40, 20, 0.1);
  explore_test::fill_box(world, 1.5, 1.0, 0.0, 2.5, 2.0, 0.7);
  explore_test::fill_box(world, 3.5, 0.0, 0.0, 3.7, 4.0, 2.0);
  explore::CameraConfig camera;
  camera.stride = 16;
  const std::vector<explore::Pose> poses = {
      {0.5, 0.5, 0.6, 1.0}, {0.5, 3.5, -0.6, 1.2}, {2.0, 3.6, -1.5, 0.8}};  // x, y, heading, z
  std::vector<explore::NodeView> views;
  for (const auto& p : poses) views.push_back(explore::compute_camera_view(world, p, camera));
  explore::EvidenceGrid belief(world.geometry, explore::BeliefConfig{});
  for (const auto& v : views) ASSERT_TRUE(each_metric_alone_matches(belief, v)) << "on the prior";
  belief.integrate(views[0]);
  for (const auto& v : views) {
    ASSERT_FALSE(v.cells.empty());
    EXPECT_TRUE(each_metric_alone_matches(belief, v)) << "after one view";
  }
}

}  // namespace
