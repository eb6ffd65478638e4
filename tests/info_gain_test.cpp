// The information-gain metrics on tiny hand-built beliefs (EvidenceGrid::set_probability) and
// hand-built views. Expected values are worked out by hand in the comments; H is the binary entropy in
// nats: H(0.5) = 0.693147, H(0.3) = 0.610864, H(0.1) = H(0.9) = 0.325083, H(0.6) = 0.673012.
// Default classes: free p < 0.2, occupied p > 0.8, otherwise unknown.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "../bench/hand_fused_walk.h"
#include "explore/belief.h"
#include "explore/core/rng.h"
#include "explore/episode/instance.h"
#include "explore/gain/fused_walk.h"
#include "explore/gain/info_gain.h"
#include "explore/world/generator.h"
#include "explore/views.h"

namespace {

using explore::BeliefConfig;
using explore::EvidenceGrid;
using explore::GainVector;
using explore::GridGeometry;
using explore::Metric;
using explore::NodeView;

double H(double p) { return explore::binary_entropy(p); }
double get(const GainVector& g, Metric m) { return g[static_cast<int>(m)]; }

GridGeometry strip(int n) {
  GridGeometry g;
  g.width = n;
  g.height = 1;
  return g;
}

/// A view whose rays list the given cells (the metrics read only the cells).
NodeView view_of(const std::vector<std::vector<std::uint32_t>>& rays) {
  NodeView v;
  std::vector<std::uint32_t> cells, ray_begin;
  for (const auto& ray : rays) {
    ray_begin.push_back(static_cast<std::uint32_t>(cells.size()));
    cells.insert(cells.end(), ray.begin(), ray.end());
  }
  ray_begin.push_back(static_cast<std::uint32_t>(cells.size()));
  v.cells = explore::RayCells(cells, ray_begin);
  for (std::size_t r = 0; r < rays.size(); ++r) v.ray_hit.push_back(v.ray_end(r));
  return v;
}

/// A belief over a strip whose cell i has probability ps[i].
EvidenceGrid belief_of(const std::vector<double>& ps) {
  EvidenceGrid b(strip(static_cast<int>(ps.size())), BeliefConfig{});
  for (std::uint32_t i = 0; i < ps.size(); ++i) b.set_probability(i, ps[i]);
  return b;
}

constexpr double kTol = 1e-6;  // probabilities and entropies are cached as float

TEST(InfoGain, HelperEntropyValues) {
  EXPECT_NEAR(H(0.5), 0.693147, 1e-6);
  EXPECT_NEAR(H(0.3), 0.610864, 1e-6);
  EXPECT_NEAR(H(0.1), 0.325083, 1e-6);
  EXPECT_NEAR(H(0.9), 0.325083, 1e-6);
}

TEST(InfoGain, VisibilityIsProductOfOneMinusP) {
  // One ray through p = 0.3 then p = 0.5 (both unknown).
  const EvidenceGrid b = belief_of({0.3, 0.5});
  const GainVector g = explore::evaluate_gain(b, view_of({{0, 1}}));
  // Occlusion aware = H(0.3) + (1 − 0.3)·H(0.5) = 0.610864 + 0.7·0.693147 = 1.096067.
  // With the reference code's bug (visibility ∏p) it would be 0.610864 + 0.3·0.693147 = 0.818808.
  EXPECT_NEAR(get(g, Metric::OcclusionAware), H(0.3) + 0.7 * H(0.5), kTol);
  EXPECT_NEAR(get(g, Metric::OcclusionAware), 1.096067, 1e-5);
  EXPECT_GT(std::abs(get(g, Metric::OcclusionAware) - (H(0.3) + 0.3 * H(0.5))), 0.2);
  // Both cells are unknown, so unobserved voxel is the same sum.
  EXPECT_NEAR(get(g, Metric::UnobservedVoxel), H(0.3) + 0.7 * H(0.5), kTol);
  // Average entropy = (0.610864 + 0.693147) / 2 = 0.652006.
  EXPECT_NEAR(get(g, Metric::AverageEntropy), (H(0.3) + H(0.5)) / 2, kTol);
  EXPECT_EQ(get(g, Metric::RearSideVoxel), 0.0);
  EXPECT_EQ(get(g, Metric::RearSideEntropy), 0.0);
  EXPECT_EQ(get(g, Metric::ProximityCount), 0.0);

  // Three cells 0.3, 0.5, 0.6: the third is weighted by 0.7·0.5 = 0.35 (bug: 0.3·0.5 = 0.15).
  const EvidenceGrid b3 = belief_of({0.3, 0.5, 0.6});
  const GainVector g3 = explore::evaluate_gain(b3, view_of({{0, 1, 2}}));
  EXPECT_NEAR(get(g3, Metric::OcclusionAware), H(0.3) + 0.7 * H(0.5) + 0.35 * H(0.6), kTol);
}

TEST(InfoGain, VisibilityRestartsOnEveryRay) {
  // Ray 1: 0.3, 0.5; ray 2: 0.5 alone, seen with visibility 1 (not 0.7·0.5 carried over).
  const EvidenceGrid b = belief_of({0.3, 0.5});
  const GainVector g = explore::evaluate_gain(b, view_of({{0, 1}, {1}}));
  EXPECT_NEAR(get(g, Metric::OcclusionAware), H(0.3) + 0.7 * H(0.5) + H(0.5), kTol);
}

TEST(InfoGain, RearSideVoxelCountsOccupiedEnteredFromUnknown) {
  // cells: 0: 0.5 (unknown), 1: 0.9 (occupied), 2: 0.1 (free)
  const EvidenceGrid b = belief_of({0.5, 0.9, 0.1});
  // unknown → occupied: counts. Rear side entropy = H(0.5)·1 + H(0.9)·0.5 = 0.693147 + 0.162542 = 0.855689.
  const GainVector a = explore::evaluate_gain(b, view_of({{0, 1}}));
  EXPECT_EQ(get(a, Metric::RearSideVoxel), 1.0);
  EXPECT_NEAR(get(a, Metric::RearSideEntropy), H(0.5) + 0.5 * H(0.9), kTol);
  // free → occupied: does not count.
  const GainVector f = explore::evaluate_gain(b, view_of({{2, 1}}));
  EXPECT_EQ(get(f, Metric::RearSideVoxel), 0.0);
  EXPECT_EQ(get(f, Metric::RearSideEntropy), 0.0);
  // unknown → free → occupied: the cell right in front is free, so it does not count.
  const GainVector uf = explore::evaluate_gain(b, view_of({{0, 2, 1}}));
  EXPECT_EQ(get(uf, Metric::RearSideVoxel), 0.0);
  EXPECT_EQ(get(uf, Metric::RearSideEntropy), 0.0);
  // Occupied as the first cell: nothing in front of it, does not count.
  const GainVector o = explore::evaluate_gain(b, view_of({{1, 0}}));
  EXPECT_EQ(get(o, Metric::RearSideVoxel), 0.0);
  // All four rays in one view: one counting ray.
  const GainVector all = explore::evaluate_gain(b, view_of({{0, 1}, {2, 1}, {0, 2, 1}, {1, 0}}));
  EXPECT_EQ(get(all, Metric::RearSideVoxel), 1.0);
  EXPECT_NEAR(get(all, Metric::RearSideEntropy), H(0.5) + 0.5 * H(0.9), kTol);
}

TEST(InfoGain, RearSideEntropyUsesOnlyTheUnknownRunBeforeTheSurface) {
  // cells: 0: 0.5, 1: 0.1, 2: 0.5, 3: 0.9, 4: 0.5; ray 0, 1, 2, 3, 4.
  // visibilities: 1, 0.5, 0.5·0.9 = 0.45, 0.45·0.5 = 0.225; the walk stops at the occupied cell 3.
  // The unknown run just before cell 3 is cell 2 alone (cell 1 is free and resets the run):
  // rear side entropy = 0.45·H(0.5) + 0.225·H(0.9) = 0.311916 + 0.073144 = 0.385060.
  const EvidenceGrid b = belief_of({0.5, 0.1, 0.5, 0.9, 0.5});
  const GainVector g = explore::evaluate_gain(b, view_of({{0, 1, 2, 3, 4}}));
  EXPECT_EQ(get(g, Metric::RearSideVoxel), 1.0);
  EXPECT_NEAR(get(g, Metric::RearSideEntropy), 0.45 * H(0.5) + 0.225 * H(0.9), kTol);
  // Two unknown cells right before the surface: both count. Ray 2, 0, 3 (cells 0.5, 0.5, 0.9):
  // 0.693147 + 0.5·0.693147 + 0.25·0.325083.
  const GainVector two = explore::evaluate_gain(b, view_of({{2, 0, 3}}));
  EXPECT_NEAR(get(two, Metric::RearSideEntropy), H(0.5) + 0.5 * H(0.5) + 0.25 * H(0.9), kTol);
  // Walk ends at the occupied cell: cell 4 behind it is in no metric. Average entropy over 4 cells.
  EXPECT_NEAR(get(g, Metric::AverageEntropy), (H(0.5) + H(0.1) + H(0.5) + H(0.9)) / 4, kTol);
  EXPECT_NEAR(get(g, Metric::OcclusionAware), H(0.5) + 0.5 * H(0.1) + 0.45 * H(0.5) + 0.225 * H(0.9), kTol);
}

TEST(InfoGain, UnobservedVoxelCountsOnlyUnknownCells) {
  // cells: 0: 0.1 (free), 1: 0.5 (unknown), 2: 0.9 (occupied), 3: 0.5; ray 0, 1, 2, 3.
  // visibilities 1, 0.9, 0.45; unobserved = 0.9·H(0.5) only (free and occupied cells excluded) = 0.623832;
  // occlusion aware = H(0.1) + 0.9·H(0.5) + 0.45·H(0.9) = 0.325083 + 0.623832 + 0.146287 = 1.095202.
  const EvidenceGrid b = belief_of({0.1, 0.5, 0.9, 0.5});
  const GainVector g = explore::evaluate_gain(b, view_of({{0, 1, 2, 3}}));
  EXPECT_NEAR(get(g, Metric::UnobservedVoxel), 0.9 * H(0.5), kTol);
  EXPECT_NEAR(get(g, Metric::OcclusionAware), H(0.1) + 0.9 * H(0.5) + 0.45 * H(0.9), kTol);
  EXPECT_NEAR(get(g, Metric::AverageEntropy), (H(0.1) + H(0.5) + H(0.9)) / 3, kTol);
}

TEST(InfoGain, ClassBoundariesInTheWalk) {
  // p = 0.2 and p = 0.8 are unknown (free is p < 0.2, occupied p > 0.8): the walk goes on past 0.8,
  // and both cells count as unknown. Cells 0.2, 0.8, 0.5: visibilities 1, 0.8, 0.16.
  const EvidenceGrid b = belief_of({0.2, 0.8, 0.5});
  const GainVector g = explore::evaluate_gain(b, view_of({{0, 1, 2}}));
  EXPECT_NEAR(get(g, Metric::UnobservedVoxel), H(0.2) + 0.8 * H(0.8) + 0.16 * H(0.5), kTol);
  EXPECT_EQ(get(g, Metric::RearSideVoxel), 0.0);
  EXPECT_NEAR(get(g, Metric::AverageEntropy), (H(0.2) + H(0.8) + H(0.5)) / 3, kTol);
}

TEST(InfoGain, AverageEntropyIsMeanOverAllTraversedCells) {
  // Ray 1: 0.5, 0.3; ray 2: 0.1. Mean over the 3 cells = (0.693147 + 0.610864 + 0.325083) / 3 = 0.543031,
  // not the mean of per-ray means ((0.652006 + 0.325083) / 2 = 0.488544).
  const EvidenceGrid b = belief_of({0.5, 0.3, 0.1});
  const GainVector g = explore::evaluate_gain(b, view_of({{0, 1}, {2}}));
  EXPECT_NEAR(get(g, Metric::AverageEntropy), (H(0.5) + H(0.3) + H(0.1)) / 3, kTol);
  EXPECT_NEAR(get(g, Metric::AverageEntropy), 0.543031, 1e-5);
  // An empty view has no cells: every metric is 0.
  const GainVector e = explore::evaluate_gain(b, view_of({}));
  for (double x : e) EXPECT_EQ(x, 0.0);
}

TEST(InfoGain, ProximityCountSumsWeightsOfUnknownCells) {
  EvidenceGrid b(strip(12), BeliefConfig{});
  // A scan along cells 0..9 that hits cell 2 gives cells 3..8 proximity weights 6, 5, 4, 3, 2, 1.
  NodeView scan = view_of({{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}});
  scan.ray_hit = {2};
  scan.hit_cells = {2};
  b.integrate(scan);
  ASSERT_EQ(b.proximity()[3], 6);
  ASSERT_EQ(b.proximity()[5], 4);
  ASSERT_EQ(b.proximity()[6], 3);
  // Now set the belief by hand: 2 occupied, 3 unknown (w 6), 4 free (w 5), 5 unknown (w 4), 6 unknown (w 3),
  // 7 unknown (w 2), 9 and 10 unknown (w 0).
  b.set_probability(2, 0.9);
  b.set_probability(3, 0.5);
  b.set_probability(4, 0.1);
  b.set_probability(5, 0.5);
  b.set_probability(6, 0.5);
  b.set_probability(7, 0.5);
  b.set_probability(9, 0.5);
  b.set_probability(10, 0.5);
  // Ray A 3, 4, 5: 6 + 4 = 10 (the free cell 4 is skipped). Ray B 6, 2, 7: 3, then the walk stops at the
  // occupied cell 2, so cell 7 is not counted. Ray C 9, 10: weights 0. Total 13.
  const GainVector g = explore::evaluate_gain(b, view_of({{3, 4, 5}, {6, 2, 7}, {9, 10}}));
  EXPECT_EQ(get(g, Metric::ProximityCount), 13.0);
}

TEST(InfoGain, MetricNames) {
  const char* names[] = {"average_entropy",   "occlusion_aware", "unobserved_voxel", "rear_side_voxel",
                         "rear_side_entropy", "proximity_count", "unknown_count"};
  ASSERT_EQ(explore::kMetricCount, 7);
  for (int i = 0; i < explore::kMetricCount; ++i) {
    EXPECT_STREQ(explore::metric_name(static_cast<Metric>(i)), names[i]);
    Metric m;
    ASSERT_TRUE(explore::parse_metric(names[i], m));
    EXPECT_EQ(static_cast<int>(m), i);
  }
  Metric m;
  EXPECT_FALSE(explore::parse_metric("occlusion", m));
}

TEST(InfoGain, UnknownCountCountsUnknownCellsBeforeTheFirstSurface) {
  // Ray 0: free, unknown, unknown, occupied, unknown (behind the surface: not reached) -> 2.
  // Ray 1: unknown, free, unknown -> 2. Unweighted: visibility and entropy do not matter.
  const EvidenceGrid b = belief_of({0.1, 0.5, 0.7, 0.9, 0.5, 0.3, 0.15, 0.6});
  const GainVector g = explore::evaluate_gain(b, view_of({{0, 1, 2, 3, 4}, {5, 6, 7}}));
  Metric m;
  ASSERT_TRUE(explore::parse_metric("unknown_count", m));
  EXPECT_EQ(get(g, m), 4.0);
  EXPECT_FALSE(explore::metric_is_feature(static_cast<int>(m)));
  EXPECT_FALSE(explore::metric_in_default_policies(static_cast<int>(m)));
}

/// The laser views of `nodes` random nodes on a 120 x 120 generated world.
explore::ProblemInstance laser_instance(const char* generator, int world_seed, int nodes, int node_seed) {
  explore::GeneratorConfig gen(generator);
  gen.width = gen.height = 120;
  auto world = std::make_shared<const explore::World>(explore::generate_world(gen, world_seed));
  return explore::build_instance(world, explore::sample_nodes(*world, nodes, node_seed), explore::LaserConfig{},
                                 "walk");
}

TEST(InfoGain, PluginWalkEqualsTheHandFusedLoopBitForBit) {
  // Half-explored beliefs of a generated world: every view's six metrics equal, bit for bit, those of
  // the hand-written fused loop the plug-ins replaced (bench/hand_fused_walk.h).
  const explore::ProblemInstance inst = laser_instance("block_world", 5, 60, 9);
  EvidenceGrid belief(inst.world->geometry, BeliefConfig{});
  explore::Rng rng(2);
  std::size_t compared = 0;
  for (int step = 0; step < 12; ++step) {
    belief.integrate(inst.views[rng.index(inst.views.size())]);
    for (const NodeView& view : inst.views) {
      const GainVector g = explore::evaluate_gain(belief, view);
      const auto want = explore_reference::hand_fused_six(belief, view);
      for (int k = 0; k < 6; ++k) {
        ASSERT_EQ(std::memcmp(&g[k], &want[k], sizeof(double)), 0) << "metric " << k;
        // The one-metric walk, which does not branch on the class (gain/metric.h, "The class").
        const double one = explore::evaluate_metric(belief, view, k);
        ASSERT_EQ(std::memcmp(&one, &want[k], sizeof(double)), 0) << "one-metric walk of metric " << k;
      }
      ++compared;
    }
  }
  EXPECT_EQ(compared, 12u * 60u);
}

TEST(InfoGain, RearSideEntropyOfLongRaysWithManyUnknownRuns) {
  // Rays of 700 and 3000 cells whose class alternates in runs of 1 to 7 cells and which end in an
  // occupied cell after an unknown run: rear_side_entropy's masked running sum (reset to +0.0 by every
  // free cell, gain/isler_metrics.h) must equal the hand-fused loop's, which branches, bit for bit, in
  // its one-metric walk and in the fused walk.
  std::vector<double> ps;
  explore::Rng rng(4);
  while (ps.size() < 3700) {
    const double p = ps.size() % 2 ? 0.1 : 0.21 + 0.09 * rng.uniform();  // free, or unknown
    for (std::size_t k = 1 + rng.index(7); k > 0; --k) ps.push_back(p);
  }
  ps[699] = ps[3699] = 0.9;   // the occupied ends
  ps[698] = ps[3698] = 0.45;  // entered from an unknown cell
  const EvidenceGrid b = belief_of(ps);
  std::vector<std::uint32_t> first(700), second(3000);
  for (std::uint32_t i = 0; i < 700; ++i) first[i] = i;
  for (std::uint32_t i = 0; i < 3000; ++i) second[i] = 700 + i;
  const NodeView view = view_of({first, second, first});
  const auto want = explore_reference::hand_fused_six(b, view);
  const int rear = static_cast<int>(Metric::RearSideEntropy);
  ASSERT_GT(want[rear], 0.0);
  const double one = explore::evaluate_metric(b, view, rear), fused = explore::evaluate_gain(b, view)[rear];
  EXPECT_EQ(std::memcmp(&one, &want[rear], sizeof(double)), 0) << one << " against " << want[rear];
  EXPECT_EQ(std::memcmp(&fused, &want[rear], sizeof(double)), 0) << fused << " against " << want[rear];
  EXPECT_EQ(explore::evaluate_metric(b, view, static_cast<int>(Metric::RearSideVoxel)), 3.0);
}

TEST(InfoGain, ClassAtTheThresholdsIsTheFloatComparison) {
  // The walk tells the class by comparing the bits of p with those of the thresholds as integers
  // (gain/fused_walk.h). At and next to each threshold, at 0 and at 1, every metric must equal the
  // hand-fused loop's, which compares the floats.
  const EvidenceGrid probe = belief_of({0.5});
  const float free_below = probe.free_below(), occupied_above = probe.occupied_above();
  const std::vector<float> edges = {0.0f,
                                    free_below,
                                    std::nextafter(free_below, 0.0f),
                                    std::nextafter(free_below, 1.0f),
                                    occupied_above,
                                    std::nextafter(occupied_above, 0.0f),
                                    std::nextafter(occupied_above, 1.0f),
                                    1.0f};
  int unknown_count = 0;
  while (std::string(explore::metric_name(unknown_count)) != "unknown_count") ++unknown_count;
  for (float last : edges) {
    for (float before : edges) {
      // A ray of an unknown cell, `before` and `last`, and one of `before` alone.
      EvidenceGrid b = belief_of({0.5, before, last});
      const NodeView view = view_of({{0, 1, 2}, {1}});
      const GainVector g = explore::evaluate_gain(b, view);
      const auto want = explore_reference::hand_fused_six(b, view);
      for (int k = 0; k < 6; ++k)
        ASSERT_EQ(std::memcmp(&g[k], &want[k], sizeof(double)), 0)
            << "metric " << k << ", p " << before << ", " << last;
      const bool before_unknown = before >= free_below && before <= occupied_above;
      const bool last_walked_unknown = before <= occupied_above && last >= free_below && last <= occupied_above;
      EXPECT_EQ(g[unknown_count], 1.0 + 2 * before_unknown + last_walked_unknown) << before << ", " << last;
    }
  }
}

TEST(InfoGain, TheLibraryWalkEqualsTheWalkCompiledHereForEveryMetric) {
  // The library runs an AVX2 form of its walks where the processor has it (gain/info_gain.cpp); this
  // test's own instantiation of the same walk is compiled for the baseline. Every registered metric,
  // unknown_count too, must be the same bit for bit, on the views of a half-explored world.
  const explore::ProblemInstance inst = laser_instance("parallel_lines", 6, 40, 3);
  EvidenceGrid belief(inst.world->geometry, BeliefConfig{});
  for (int i = 0; i < 8; ++i) belief.integrate(inst.views[static_cast<std::size_t>(i * 5)]);
  ::testing::Test::RecordProperty("library_walk_avx2", explore::gain_walk_uses_avx2() ? "yes" : "no");
  for (const NodeView& view : inst.views) {
    const GainVector g = explore::evaluate_gain(belief, view);
    const auto here = explore::fused_walk(belief, view, explore::RegisteredMetrics{});
    for (int k = 0; k < explore::kMetricCount; ++k) {
      ASSERT_EQ(std::memcmp(&g[k], &here[k], sizeof(double)), 0) << explore::metric_name(k);
      const double one = explore::evaluate_metric(belief, view, k);
      ASSERT_EQ(std::memcmp(&one, &here[k], sizeof(double)), 0) << "one-metric walk of " << explore::metric_name(k);
    }
  }
}

/// A view's rays read from plain lists (its decoded cells): the input of the reference walk below.
struct ListRays {
  const std::vector<std::uint32_t>& cells;
  const NodeView& view;
  std::uint32_t at(std::size_t i) const { return i < cells.size() ? cells[i] : 0; }
  std::uint32_t first(std::size_t r) const { return at(view.ray_begin(r)); }
  std::uint32_t lead(std::size_t r) const { return at(view.cells.lead_position(r)); }
  std::uint32_t next(std::uint32_t, std::uint32_t i) const { return at(i); }
};

void expect_walk_of_lists(const EvidenceGrid& belief, const NodeView& view) {
  const std::vector<std::uint32_t> cells = view.cells.decoded();
  const GainVector g = explore::evaluate_gain(belief, view);
  const auto want = explore_reference::hand_fused_six(belief, view, ListRays{cells, view});
  for (int k = 0; k < 6; ++k) ASSERT_EQ(std::memcmp(&g[k], &want[k], sizeof(double)), 0) << "metric " << k;
}

TEST(InfoGain, BothRayFormsWalkAsThePlainListsBitForBit) {
  // Coded views (a laser's, one byte per cell) and a plain one (rays of unrelated cells: too many
  // distinct steps for the codes) give the metrics of the same walk over their cells as plain lists.
  explore::GeneratorConfig gen("block_world");
  gen.width = gen.height = 120;
  auto world = std::make_shared<const explore::World>(explore::generate_world(gen, 5));
  const explore::ProblemInstance inst =
      explore::build_instance(world, explore::sample_nodes(*world, 20, 9), explore::LaserConfig{}, "walk");
  EvidenceGrid belief(world->geometry, BeliefConfig{});
  for (int n = 0; n < 5; ++n) belief.integrate(inst.views[n]);
  for (const NodeView& view : inst.views) {
    ASSERT_TRUE(view.cells.coded());
    expect_walk_of_lists(belief, view);
  }
  explore::Rng rng(4);
  std::vector<std::vector<std::uint32_t>> rays(300);
  for (auto& ray : rays)
    for (std::size_t k = rng.index(40); k > 0; --k)
      ray.push_back(static_cast<std::uint32_t>(rng.index(world->cells.size())));
  const NodeView plain = view_of(rays);
  ASSERT_FALSE(plain.cells.coded());
  expect_walk_of_lists(belief, plain);
}

}  // namespace
