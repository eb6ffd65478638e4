// compute_node_view on hand-built worlds: where a ray's measurement stops (first occupied cell), which
// cells are free, that the ray's cell list continues past the hit, that Outside cells end a ray without
// a hit, and the number and angular layout of the rays (fov centred on the heading).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "explore/sensor/laser.h"
#include "test_util.h"

namespace {

using explore::CellState;
using explore::LaserConfig;
using explore::NodeView;
using explore::Pose;
using explore::World;
using explore_test::free_world;
using explore_test::kPi;
using explore_test::set_cell;

/// One ray exactly along the heading: with rays = 1 the only angle is heading − fov/2 + fov/2 = heading.
LaserConfig single_ray(double range) {
  LaserConfig c;
  c.fov_deg = 1.0;
  c.rays = 1;
  c.range = range;
  return c;
}

std::vector<std::uint32_t> free_cells(const NodeView& v, const World& w) {
  return v.measured_cells(w.geometry.size()).free;
}

std::vector<std::uint32_t> row_cells(const World& w, int from, int to, int cy) {
  std::vector<std::uint32_t> out;
  for (int cx = from; from <= to ? cx <= to : cx >= to; cx += from <= to ? 1 : -1)
    out.push_back(w.geometry.index(cx, cy));
  return out;
}

TEST(Laser, RayStopsMeasuringAtFirstOccupiedCellButCellsContinue) {
  World w = free_world(10, 10);
  set_cell(w, 4, 5, CellState::Occupied);
  set_cell(w, 6, 5, CellState::Occupied);  // second obstacle on the same ray: not a hit of this ray
  const NodeView v = explore::compute_laser_view(w, Pose{0.5, 5.5, 0.0}, single_ray(100.0));
  ASSERT_EQ(v.ray_count(), 1u);
  ASSERT_EQ(v.cells.ray_count(), 1u);
  // The cell list ignores obstacles and runs to the map border: cells (0..9, 5).
  EXPECT_EQ(v.cells.decoded(), row_cells(w, 0, 9, 5));
  EXPECT_EQ(v.ray_begin(0), 0u);
  EXPECT_EQ(v.ray_end(0), 10u);
  // The measurement ends at position 4, the first occupied cell.
  EXPECT_EQ(v.ray_hit[0], 4u);
  EXPECT_TRUE(v.ray_has_hit(0));
  EXPECT_EQ(v.hit_cells, std::vector<std::uint32_t>{w.geometry.index(4, 5)});
  EXPECT_EQ(free_cells(v, w), row_cells(w, 0, 3, 5));  // ascending indices, same as the row order here
}

TEST(Laser, RayTowardsNegativeX) {
  World w = free_world(10, 4);
  set_cell(w, 3, 2, CellState::Occupied);
  const NodeView v = explore::compute_laser_view(w, Pose{8.5, 2.5, kPi}, single_ray(100.0));
  EXPECT_EQ(v.cells.decoded(), row_cells(w, 8, 0, 2));
  EXPECT_EQ(v.ray_hit[0], 5u);  // cells 8, 7, 6, 5, 4 before the hit at 3
  EXPECT_EQ(v.hit_cells, std::vector<std::uint32_t>{w.geometry.index(3, 2)});
  auto expected_free = row_cells(w, 4, 8, 2);
  EXPECT_EQ(free_cells(v, w), expected_free);
}

TEST(Laser, OutsideCellEndsRayWithoutHit) {
  World w = free_world(10, 10);
  set_cell(w, 3, 5, CellState::Outside);
  set_cell(w, 6, 5, CellState::Occupied);  // beyond the Outside cell: never reached
  const NodeView v = explore::compute_laser_view(w, Pose{0.5, 5.5, 0.0}, single_ray(100.0));
  EXPECT_EQ(v.cells.decoded(), row_cells(w, 0, 2, 5));
  EXPECT_FALSE(v.ray_has_hit(0));
  EXPECT_EQ(v.ray_hit[0], v.ray_end(0));
  EXPECT_TRUE(v.hit_cells.empty());
  EXPECT_EQ(free_cells(v, w), row_cells(w, 0, 2, 5));
}

TEST(Laser, MaximumRangeEndsRayWithoutHit) {
  World w = free_world(10, 10);
  set_cell(w, 6, 5, CellState::Occupied);
  // From x = 0.5 a 3.2 m ray ends at x = 3.7, in cell 3: cells 0..3, the obstacle at 6 is out of range.
  const NodeView v = explore::compute_laser_view(w, Pose{0.5, 5.5, 0.0}, single_ray(3.2));
  EXPECT_EQ(v.cells.decoded(), row_cells(w, 0, 3, 5));
  EXPECT_FALSE(v.ray_has_hit(0));
  EXPECT_TRUE(v.hit_cells.empty());
  // Obstacle at exactly the last cell in range: hit.
  set_cell(w, 3, 5, CellState::Occupied);
  const NodeView v2 = explore::compute_laser_view(w, Pose{0.5, 5.5, 0.0}, single_ray(3.2));
  EXPECT_TRUE(v2.ray_has_hit(0));
  EXPECT_EQ(v2.ray_hit[0], 3u);
  EXPECT_EQ(v2.hit_cells, std::vector<std::uint32_t>{w.geometry.index(3, 5)});
}

TEST(Laser, SharedCellsAreListedOnceInFreeAndHitSets) {
  World w = free_world(10, 10);
  for (int cy = 0; cy < 10; ++cy) set_cell(w, 5, cy, CellState::Occupied);  // a wall at x ∈ [5, 6)
  LaserConfig c;
  c.fov_deg = 2.0;  // two rays at ±0.5°: at x = 5 they are 0.02 m off the row centre, both in row 5
  c.rays = 2;
  c.range = 100.0;
  const NodeView v = explore::compute_laser_view(w, Pose{2.5, 5.5, 0.0}, c);
  ASSERT_EQ(v.ray_count(), 2u);
  for (std::size_t r = 0; r < 2; ++r) {
    ASSERT_TRUE(v.ray_has_hit(r));
    EXPECT_EQ(v.cells.at(v.ray_hit[r]), w.geometry.index(5, 5));
    EXPECT_EQ(v.ray_hit[r] - v.ray_begin(r), 3u);  // cells 2, 3, 4 before the wall
  }
  EXPECT_EQ(v.hit_cells, std::vector<std::uint32_t>{w.geometry.index(5, 5)});
  EXPECT_EQ(free_cells(v, w), row_cells(w, 2, 4, 5));
  // Both rays still list the cells behind the wall (to the border): 8 cells each.
  EXPECT_EQ(v.ray_end(0) - v.ray_begin(0), 8u);
  EXPECT_EQ(v.ray_end(1) - v.ray_begin(1), 8u);
}

TEST(Laser, RayCountAndAngularLayout) {
  const World w = free_world(100, 100);
  const Pose pose{50.3, 49.6, 0.7};
  struct Case {
    double fov_deg;
    int rays;
  };
  for (const Case k : {Case{90.0, 4}, Case{360.0, 8}, Case{60.0, 7}, Case{10.0, 1}}) {
    LaserConfig c;
    c.fov_deg = k.fov_deg;
    c.rays = k.rays;
    c.range = 40.0;
    const NodeView v = explore::compute_laser_view(w, pose, c);
    ASSERT_EQ(v.ray_count(), static_cast<std::size_t>(k.rays));
    ASSERT_EQ(v.cells.ray_count(), static_cast<std::size_t>(k.rays));
    EXPECT_EQ(v.ray_end(k.rays - 1), v.cells.size());
    EXPECT_TRUE(v.hit_cells.empty());  // nothing to hit in an empty world
    const double fov = k.fov_deg * kPi / 180.0;
    for (int r = 0; r < k.rays; ++r) {
      const std::uint32_t first = v.cells.at(v.ray_begin(r)), last = v.cells.at(v.ray_end(r) - 1);
      EXPECT_EQ(first, w.geometry.index(50, 49)) << "ray " << r << " must start in the pose's cell";
      // The last cell's centre lies within half a cell diagonal of the ray's end point (40 m away), so its
      // bearing from the pose is within atan(0.71 / 39.3) ≈ 1.04° of the ray's angle.
      const double expected = pose.heading - fov / 2 + fov * (r + 0.5) / k.rays;
      const double cx = w.geometry.cell_center_x(static_cast<int>(last % 100));
      const double cy = w.geometry.cell_center_y(static_cast<int>(last / 100));
      const double bearing = std::atan2(cy - pose.y, cx - pose.x);
      const double diff = std::remainder(bearing - expected, 2 * kPi);
      EXPECT_LT(std::abs(diff), 1.1 * kPi / 180.0) << "fov " << k.fov_deg << " ray " << r;
      const double reach = std::hypot(cx - pose.x, cy - pose.y);
      EXPECT_NEAR(reach, 40.0, 0.75);
    }
  }
}

}  // namespace
