// The six information-gain metrics and the belief update in 3D, on hand-built voxel scenes seen through
// the depth camera: the same code as in 2D, so these check the 3D geometry that feeds it.
// H(0.5) = 0.693147, H(0.1) = 0.325083, H(0.95) = 0.198515 nats.
#include <gtest/gtest.h>

#include <cmath>

#include "explore/belief.h"
#include "explore/gain/info_gain.h"
#include "explore/sensor/camera.h"
#include "test_util.h"

namespace {

using explore::CameraConfig;
using explore::EvidenceGrid;
using explore::Metric;
using explore::Pose;

double get(const explore::GainVector& g, Metric m) { return g[static_cast<int>(m)]; }
double H(double p) { return explore::binary_entropy(p); }

/// A one-pixel camera: its single ray runs along the optical axis.
CameraConfig pinhole_ray(double max_range) {
  CameraConfig c;
  c.width = 1, c.height = 1, c.cx = 0, c.cy = 0, c.stride = 1;
  c.min_range = 0.0, c.max_range = max_range;
  return c;
}

TEST(Gain3d, OneRayThroughAHandSetVoxelColumn) {
  // Voxels of 1 m along z (a vertical ray looking down through a 1 x 1 x 6 column): from the top,
  // p = 0.1 (free), 0.5, 0.5 (unknown), 0.95 (occupied), then 0.5 behind it.
  auto world = explore_test::free_world_3d(1, 1, 6, 1.0);
  EvidenceGrid belief(world.geometry, explore::BeliefConfig{});
  const double ps[6] = {0.5, 0.95, 0.5, 0.5, 0.1, 0.5};  // index = z layer (0 at the bottom)
  for (int z = 0; z < 6; ++z) belief.set_probability(world.geometry.index(0, 0, z), ps[z]);
  Pose p{0.5, 0.5, 0.0, 5.5};
  p.pitch = 3.14159265358979323846 / 2;  // straight down
  const auto view = explore::compute_camera_view(world, p, pinhole_ray(10));
  ASSERT_EQ(view.ray_count(), 1u);
  ASSERT_EQ(view.ray_end(0), 6u) << "the ray walks all six voxels to the bottom of the grid";
  for (int i = 0; i < 6; ++i) EXPECT_EQ(view.cells.at(i), world.geometry.index(0, 0, 5 - i));
  const auto g = explore::evaluate_gain(belief, view);
  // The walk visits z = 5 (0.5), 4 (0.1), 3 (0.5), 2 (0.5), 1 (0.95, occupied: included, then stop).
  // Visibility P_v: 1, 0.5, 0.45, 0.225, 0.1125.
  const double oa = 1 * H(0.5) + 0.5 * H(0.1) + 0.45 * H(0.5) + 0.225 * H(0.5) + 0.1125 * H(0.95);
  EXPECT_NEAR(get(g, Metric::AverageEntropy), (3 * H(0.5) + H(0.1) + H(0.95)) / 5, 1e-6);
  EXPECT_NEAR(get(g, Metric::OcclusionAware), oa, 1e-6);
  EXPECT_NEAR(get(g, Metric::UnobservedVoxel), 1 * H(0.5) + 0.45 * H(0.5) + 0.225 * H(0.5), 1e-6);
  EXPECT_NEAR(get(g, Metric::RearSideVoxel), 1.0, 1e-12);
  EXPECT_NEAR(get(g, Metric::RearSideEntropy), 0.45 * H(0.5) + 0.225 * H(0.5) + 0.1125 * H(0.95), 1e-6);
}

TEST(Gain3d, ViewsOfUnknownSpaceScoreAboveViewsOfKnownSpace) {
  // A 3 m cube at 0.1 m with a box in the middle. The belief knows the half x < 1.5 (free there, the
  // box's near face occupied); the far half is unknown. A view into the far half must score higher on
  // the metrics that look for unknown space than a view of the known half.
  auto world = explore_test::free_world_3d(30, 30, 30, 0.1);
  explore_test::fill_box(world, 1.3, 1.3, 1.3, 1.7, 1.7, 1.7);
  const auto& geo = world.geometry;
  EvidenceGrid belief(geo, explore::BeliefConfig{});
  for (int z = 0; z < 30; ++z)
    for (int y = 0; y < 30; ++y)
      for (int x = 0; x < 15; ++x) {
        const auto idx = geo.index(x, y, z);
        belief.set_probability(idx, world.cells[idx] == explore::CellState::Occupied ? 0.97 : 0.12);
      }
  CameraConfig c;
  c.width = 64, c.height = 48, c.fx = c.fy = 50, c.cx = 31.5, c.cy = 23.5, c.stride = 4, c.max_range = 3.0;
  const Pose known{0.3, 1.5, 3.14159265358979323846, 1.5};  // at x = 0.3 looking towards -x: known space only
  const Pose unknown{2.7, 1.5, 3.14159265358979323846,
                     1.5};  // at x = 2.7 looking back at the box through unknown space
  const auto gk = explore::evaluate_gain(belief, explore::compute_camera_view(world, known, c));
  const auto gu = explore::evaluate_gain(belief, explore::compute_camera_view(world, unknown, c));
  // (Not occlusion_aware: each unknown voxel halves the visibility, while clamped free voxels keep
  // H(0.12) = 0.367 nats at visibility 0.88^k, so long rays through known free space can outscore it.)
  for (Metric m : {Metric::AverageEntropy, Metric::UnobservedVoxel, Metric::RearSideEntropy})
    EXPECT_GT(get(gu, m), get(gk, m) + 1e-6) << explore::metric_name(m);
  EXPECT_EQ(get(gk, Metric::UnobservedVoxel), 0.0);
  // Rays from the unknown side reach the box's known occupied face (x < 1.5) through unknown voxels.
  EXPECT_GT(get(gu, Metric::RearSideVoxel), 0.0);
  EXPECT_EQ(get(gk, Metric::RearSideVoxel), 0.0);
}

TEST(Gain3d, BeliefUpdateFromACameraViewMarksFreeSpaceAndTheSurface) {
  auto world = explore_test::free_world_3d(30, 30, 30, 0.1);
  explore_test::fill_box(world, 1.5, 1.0, 1.0, 2.0, 2.0, 2.0);
  EvidenceGrid belief(world.geometry, explore::BeliefConfig{});
  CameraConfig c;
  c.width = 64, c.height = 48, c.fx = c.fy = 60, c.cx = 31.5, c.cy = 23.5, c.stride = 4;
  const auto view = explore::compute_camera_view(world, Pose{0.55, 1.5, 0.0, 1.5}, c);
  belief.integrate(view);
  ASSERT_FALSE(view.hit_cells.empty());
  for (auto h : view.hit_cells) {
    EXPECT_EQ(world.cells[h], explore::CellState::Occupied);
    EXPECT_GT(belief.probability(h), 0.5);
  }
  for (auto f : view.measured_cells(world.geometry.size()).free) {
    EXPECT_EQ(world.cells[f], explore::CellState::Free);
    EXPECT_LT(belief.probability(f), 0.5);
  }
  // Voxels behind the surface are untouched.
  const auto behind = world.geometry.index(22, 15, 15);
  EXPECT_FLOAT_EQ(static_cast<float>(belief.probability(behind)), 0.5f);
}

}  // namespace
