// EvidenceGrid: exact log-odds updates (defaults hit 0.7, miss 0.4, prior 0.5), clamping to
// [0.12, 0.97], the free/unknown/occupied classes at 0.2 / 0.8, one update per cell per scan
// (per_ray_updates = false) or per ray (the default), and the proximity weights behind observed surfaces.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "explore/belief.h"
#include "explore/sensor/laser.h"
#include "test_util.h"

namespace {

using explore::BeliefClass;
using explore::BeliefConfig;
using explore::EvidenceGrid;
using explore::GridGeometry;
using explore::NodeView;

GridGeometry strip(int n) {
  GridGeometry g;
  g.width = n;
  g.height = 1;
  return g;
}

/// One ray over cells [first, first + count) of a strip; the measurement ends at cell `hit_at` (an absolute
/// position in the ray), or without a hit if hit_at < 0.
NodeView line_view(std::uint32_t first, std::uint32_t count, int hit_at) {
  NodeView v;
  std::vector<std::uint32_t> cells;
  for (std::uint32_t i = 0; i < count; ++i) cells.push_back(first + i);
  v.cells = explore::RayCells(cells, {0, count});
  const std::uint32_t hit = hit_at < 0 ? count : static_cast<std::uint32_t>(hit_at);
  v.ray_hit = {hit};
  if (hit < count) v.hit_cells.push_back(first + hit);
  return v;
}

double sigmoid(double l) { return 1.0 / (1.0 + std::exp(-l)); }

TEST(Belief, PriorEverywhereBeforeAnyMeasurement) {
  EvidenceGrid b(strip(5), BeliefConfig{});
  for (std::uint32_t c = 0; c < 5; ++c) {
    EXPECT_FLOAT_EQ(b.probability(c), 0.5f);
    EXPECT_FLOAT_EQ(b.cells()[c].entropy, static_cast<float>(std::log(2.0)));
    EXPECT_EQ(b.classify(c), BeliefClass::Unknown);
    EXPECT_EQ(b.proximity()[c], 0);
  }
}

TEST(Belief, ExactLogOddsAfterMissesAndHits) {
  EvidenceGrid b(strip(6), BeliefConfig{});
  const NodeView v = line_view(0, 4, 3);  // cells 0, 1, 2 missed, cell 3 hit; 4 and 5 untouched
  b.integrate(v);
  // One miss: logit 0 + logit(0.4) → p = 0.4. One hit: p = 0.7.
  EXPECT_NEAR(b.probability(0), 0.4, 1e-6);
  EXPECT_NEAR(b.probability(2), 0.4, 1e-6);
  EXPECT_NEAR(b.probability(3), 0.7, 1e-6);
  EXPECT_NEAR(b.probability(4), 0.5, 1e-7);
  EXPECT_NEAR(b.cells()[3].entropy, explore::binary_entropy(0.7), 1e-6);
  b.integrate(v);
  // Two misses: 0.4² / (0.4² + 0.6²) = 0.16 / 0.52 = 0.307692. Two hits: 0.49 / 0.58 = 0.844828.
  EXPECT_NEAR(b.probability(0), 0.16 / 0.52, 1e-6);
  EXPECT_NEAR(b.probability(3), 0.49 / 0.58, 1e-6);
  EXPECT_NEAR(b.cells()[3].entropy, explore::binary_entropy(0.49 / 0.58), 1e-6);
  EXPECT_NEAR(b.probability(5), 0.5, 1e-7);
}

TEST(Belief, ClampsAtMinAndMaxAndKeepsClampedLogOdds) {
  EvidenceGrid b(strip(4), BeliefConfig{});
  const NodeView v = line_view(0, 2, 1);  // cell 0 missed, cell 1 hit
  for (int i = 0; i < 40; ++i) b.integrate(v);
  EXPECT_NEAR(b.probability(0), 0.12, 1e-6);
  EXPECT_NEAR(b.probability(1), 0.97, 1e-6);
  // The stored log-odds are the clamped ones: one opposite measurement moves away from the clamp at once.
  // 0.97 then a miss: 0.97·0.4 / (0.97·0.4 + 0.03·0.6) = 0.388 / 0.406.
  NodeView miss_only = line_view(1, 1, -1);  // cell 1 missed
  b.integrate(miss_only);
  EXPECT_NEAR(b.probability(1), 0.388 / 0.406, 1e-5);
  // 0.12 then a hit: 0.12·0.7 / (0.12·0.7 + 0.88·0.3) = 0.084 / 0.348.
  NodeView hit_only = line_view(0, 1, 0);
  b.integrate(hit_only);
  EXPECT_NEAR(b.probability(0), 0.084 / 0.348, 1e-5);
}

TEST(Belief, ClassThresholds) {
  EvidenceGrid b(strip(8), BeliefConfig{});
  const double ps[] = {0.05, 0.19, 0.2, 0.5, 0.8, 0.81, 0.97, 0.199};
  const BeliefClass expected[] = {BeliefClass::Free,     BeliefClass::Free,    BeliefClass::Unknown,
                                  BeliefClass::Unknown,  BeliefClass::Unknown, BeliefClass::Occupied,
                                  BeliefClass::Occupied, BeliefClass::Free};
  for (std::uint32_t c = 0; c < 8; ++c) {
    b.set_probability(c, ps[c]);
    EXPECT_EQ(b.classify(c), expected[c]) << "p = " << ps[c];
    EXPECT_NEAR(b.cells()[c].entropy, explore::binary_entropy(ps[c]), 1e-6);
  }
  // Repeated misses: 3 → 0.064 / 0.28 = 0.2286 (unknown), 4 → 0.0256 / 0.1552 = 0.1649 (free).
  EvidenceGrid m(strip(2), BeliefConfig{});
  const NodeView miss = line_view(0, 1, -1);
  for (int i = 0; i < 3; ++i) m.integrate(miss);
  EXPECT_NEAR(m.probability(0), 0.064 / 0.28, 1e-6);
  EXPECT_EQ(m.classify(0), BeliefClass::Unknown);
  m.integrate(miss);
  EXPECT_NEAR(m.probability(0), 0.0256 / 0.1552, 1e-6);
  EXPECT_EQ(m.classify(0), BeliefClass::Free);
  // Hits: one → 0.7 (unknown), two → 0.8448 (occupied).
  const NodeView hit = line_view(1, 1, 0);
  m.integrate(hit);
  EXPECT_EQ(m.classify(1), BeliefClass::Unknown);
  m.integrate(hit);
  EXPECT_EQ(m.classify(1), BeliefClass::Occupied);
}

/// A 20 x 20 world with a wall at x ∈ [15, 16) and a scan of `rays` rays within ±1° of +x from (10.5, 10.5):
/// every ray starts in the pose's cell (10, 10), crosses (11..14, 10) and hits wall cell (15, 10).
NodeView fan_at_wall(const explore::World& w, int rays) {
  explore::LaserConfig laser;
  laser.fov_deg = 2.0;
  laser.rays = rays;
  laser.range = 100.0;
  return explore::compute_laser_view(w, explore::Pose{10.5, 10.5, 0.0}, laser);
}

explore::World wall_world() {
  explore::World w = explore_test::free_world(20, 20);
  for (int cy = 0; cy < 20; ++cy) w.cells[w.geometry.index(15, cy)] = explore::CellState::Occupied;
  return w;
}

void expect_fan_premise(const explore::World& w, const NodeView& v, int rays) {
  const std::uint32_t pose_cell = w.geometry.index(10, 10), wall_cell = w.geometry.index(15, 10);
  int pose_count = 0, wall_hits = 0;
  for (std::size_t r = 0; r < v.ray_count(); ++r) {
    pose_count += v.cells.at(v.ray_begin(r)) == pose_cell;
    wall_hits += v.ray_has_hit(r) && v.cells.at(v.ray_hit[r]) == wall_cell;
  }
  ASSERT_EQ(pose_count, rays);  // the premise: the cell is on every ray
  ASSERT_EQ(wall_hits, rays);
}

TEST(Belief, PerScanModeUpdatesCellCrossedBySeveralRaysOnce) {
  // belief.per_ray_updates = false (OctoMap insertPointCloud): one update per cell per scan.
  const explore::World w = wall_world();
  const NodeView v = fan_at_wall(w, 8);
  expect_fan_premise(w, v, 8);
  BeliefConfig c;
  c.per_ray_updates = false;
  EvidenceGrid b(w.geometry, c);
  b.integrate(v);
  EXPECT_NEAR(b.probability(w.geometry.index(10, 10)), 0.4, 1e-6);  // once, not eight times
  EXPECT_NEAR(b.probability(w.geometry.index(12, 10)), 0.4, 1e-6);
  EXPECT_NEAR(b.probability(w.geometry.index(15, 10)), 0.7, 1e-6);
  EXPECT_NEAR(b.probability(w.geometry.index(17, 10)), 0.5, 1e-7);  // behind the wall: not measured
}

TEST(Belief, PerRayModeUpdatesOncePerRay) {
  // Default belief.per_ray_updates = true (docs/CONFIG.md): a cell crossed by k rays gets k updates.
  ASSERT_TRUE(BeliefConfig{}.per_ray_updates);
  const explore::World w = wall_world();
  const NodeView v = fan_at_wall(w, 2);
  expect_fan_premise(w, v, 2);
  EvidenceGrid b(w.geometry, BeliefConfig{});
  b.integrate(v);
  // Two misses: 0.16 / 0.52 = 0.307692; two hits: 0.49 / 0.58 = 0.844828.
  EXPECT_NEAR(b.probability(w.geometry.index(10, 10)), 0.16 / 0.52, 1e-6);
  EXPECT_NEAR(b.probability(w.geometry.index(14, 10)), 0.16 / 0.52, 1e-6);
  EXPECT_NEAR(b.probability(w.geometry.index(15, 10)), 0.49 / 0.58, 1e-6);
  EXPECT_NEAR(b.probability(w.geometry.index(17, 10)), 0.5, 1e-7);
  // Eight rays: eight misses clamp at 0.12, eight hits at 0.97.
  EvidenceGrid b8(w.geometry, BeliefConfig{});
  b8.integrate(fan_at_wall(w, 8));
  EXPECT_NEAR(b8.probability(w.geometry.index(10, 10)), 0.12, 1e-6);
  EXPECT_NEAR(b8.probability(w.geometry.index(15, 10)), 0.97, 1e-6);
}

TEST(Belief, ProximityWeightsBehindHit) {
  // proximity_depth 6: the k-th cell behind the hit (k = 1..6) weighs 7 − k.
  EvidenceGrid b(strip(12), BeliefConfig{});
  b.integrate(line_view(0, 10, 2));  // hit at cell 2; cells 3..8 get 6..1, cell 9 (k = 7) gets 0
  const std::vector<int> expected1 = {0, 0, 0, 6, 5, 4, 3, 2, 1, 0, 0, 0};
  for (std::uint32_t c = 0; c < 12; ++c) EXPECT_EQ(b.proximity()[c], expected1[c]) << "cell " << c;
  // A second scan hitting at cell 5: the minimum distance over rays wins (largest weight).
  b.integrate(line_view(0, 10, 5));  // cells 6..9 get 6, 5, 4, 3
  const std::vector<int> expected2 = {0, 0, 0, 6, 5, 4, 6, 5, 4, 3, 0, 0};
  for (std::uint32_t c = 0; c < 12; ++c) EXPECT_EQ(b.proximity()[c], expected2[c]) << "cell " << c;
  // A ray without a hit adds nothing.
  b.integrate(line_view(0, 12, -1));
  EXPECT_EQ(b.proximity()[10], 0);
  EXPECT_EQ(b.proximity()[11], 0);
}

TEST(Belief, ProximityDepthSetting) {
  BeliefConfig c;
  c.proximity_depth = 2;
  EvidenceGrid b(strip(8), c);
  b.integrate(line_view(0, 8, 1));
  const std::vector<int> expected = {0, 0, 2, 1, 0, 0, 0, 0};
  for (std::uint32_t i = 0; i < 8; ++i) EXPECT_EQ(b.proximity()[i], expected[i]) << "cell " << i;
  c.proximity_depth = 0;
  EvidenceGrid none(strip(8), c);
  none.integrate(line_view(0, 8, 1));
  for (std::uint32_t i = 0; i < 8; ++i) EXPECT_EQ(none.proximity()[i], 0);
}

TEST(Belief, AssignLevelsEqualsSetProbabilityCellByCell) {
  // Every level of a ROS OccupancyGrid (and unknown), on a grid with proximity recorded before: the same
  // floats as set_probability on a fresh grid, proximity cleared; a refused level changes nothing.
  BeliefConfig config;
  EvidenceGrid want(strip(110), config), got(strip(110), config);
  std::vector<std::int8_t> levels(110);
  for (int i = 0; i < 110; ++i) {
    levels[i] = static_cast<std::int8_t>(i <= 100 ? i : -1);
    if (levels[i] >= 0)
      want.set_probability(static_cast<std::uint32_t>(i),
                           std::clamp(levels[i] / 100.0, config.clamp_min, config.clamp_max));
  }
  got.integrate(line_view(0, 10, 2));
  const std::uint64_t revision = got.revision();
  got.assign_levels(levels, "map.data");
  EXPECT_GT(got.revision(), revision);
  for (std::uint32_t c = 0; c < 110; ++c) {
    EXPECT_EQ(got.cells()[c].p, want.cells()[c].p) << "cell " << c;
    EXPECT_EQ(got.cells()[c].entropy, want.cells()[c].entropy) << "cell " << c;
    EXPECT_EQ(got.proximity()[c], 0) << "cell " << c;
  }
  // The log-odds too: one more hit moves both the same way.
  for (std::uint32_t c : {1u, 50u, 105u}) {
    EvidenceGrid a = got, b = want;
    a.integrate(line_view(c, 1, 0));
    b.integrate(line_view(c, 1, 0));
    EXPECT_EQ(a.cells()[c].p, b.cells()[c].p) << "cell " << c;
  }
  std::vector<std::int8_t> bad = levels;
  bad[7] = -2;
  EvidenceGrid kept = got;
  explore_test::expect_input_error([&] { got.assign_levels(bad, "map.data"); }, "map.data: cell 7 is -2");
  for (std::uint32_t c = 0; c < 110; ++c) EXPECT_EQ(got.cells()[c].p, kept.cells()[c].p);
  explore_test::expect_input_error([&] { got.assign_levels(std::vector<std::int8_t>(3, 0), "map.data"); },
                                   "3 cells for a grid of 110");
}

TEST(Belief, SigmoidHelperSanity) {
  // logit and binary_entropy, used by the expected values above.
  EXPECT_NEAR(sigmoid(explore::logit(0.3)), 0.3, 1e-12);
  EXPECT_NEAR(explore::binary_entropy(0.5), std::log(2.0), 1e-12);
  EXPECT_EQ(explore::binary_entropy(0.0), 0.0);
  EXPECT_EQ(explore::binary_entropy(1.0), 0.0);
}

}  // namespace
