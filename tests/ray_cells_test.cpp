// RayCells, the compact cell lists of a view's rays: both forms (one byte per cell naming its step, and
// plain indices when a view takes more distinct steps than a byte names) read back exactly the lists
// they were built from, through every way of reading them.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "explore/core/rng.h"
#include "explore/episode/instance.h"
#include "explore/sensor/camera.h"
#include "explore/sensor/ray_cells.h"
#include "explore/sensor/sensor.h"
#include "explore/world/generator.h"
#include "explore/views.h"

namespace {

using explore::RayCells;

struct Lists {
  std::vector<std::uint32_t> cells, ray_begin;
};

/// Rays of a 3D traversal on a 40 × 30 × 20 grid: each step goes to a face neighbour (one sign per axis
/// and ray), lengths 0 to 60, so empty and one-cell rays occur.
Lists traversal_rays(int rays, std::uint64_t seed) {
  explore::Rng rng(seed);
  const std::int64_t stride[3] = {1, 40, 40 * 30};
  Lists l;
  for (int r = 0; r < rays; ++r) {
    l.ray_begin.push_back(static_cast<std::uint32_t>(l.cells.size()));
    int c[3] = {static_cast<int>(rng.index(40)), static_cast<int>(rng.index(30)), static_cast<int>(rng.index(20))};
    const int size[3] = {40, 30, 20}, sign[3] = {rng.index(2) ? 1 : -1, rng.index(2) ? 1 : -1, rng.index(2) ? 1 : -1};
    const std::size_t length = rng.index(61);
    for (std::size_t k = 0; k < length; ++k) {
      l.cells.push_back(static_cast<std::uint32_t>(c[0] * stride[0] + c[1] * stride[1] + c[2] * stride[2]));
      const std::size_t axis = rng.index(3);
      if (c[axis] + sign[axis] < 0 || c[axis] + sign[axis] >= size[axis]) break;
      c[axis] += sign[axis];
    }
  }
  l.ray_begin.push_back(static_cast<std::uint32_t>(l.cells.size()));
  return l;
}

/// Every way of reading `rays` gives back `want`.
void expect_reads(const RayCells& rays, const Lists& want) {
  ASSERT_EQ(rays.ray_count() + 1, want.ray_begin.size());
  ASSERT_EQ(rays.size(), want.cells.size());
  EXPECT_EQ(rays.decoded(), want.cells);
  for (std::size_t p = 0; p < want.cells.size(); p += 7) EXPECT_EQ(rays.at(p), want.cells[p]) << "position " << p;
  rays.visit([&](const auto& form) {
    for (std::size_t r = 0; r < rays.ray_count(); ++r) {
      const std::uint32_t b = want.ray_begin[r], e = want.ray_begin[r + 1];
      ASSERT_EQ(rays.begin(r), b);
      ASSERT_EQ(rays.end(r), e);
      if (b == e) continue;
      const std::uint32_t lead = rays.lead_position(r);
      EXPECT_EQ(lead, e - b > RayCells::kLead ? b + RayCells::kLead : e - 1);
      EXPECT_EQ(form.lead(r), want.cells[lead]);
      std::uint32_t c = form.first(r);
      for (std::uint32_t i = b; i < e; c = form.next(c, ++i))
        ASSERT_EQ(c, want.cells[i]) << "ray " << r << " position " << i;
      std::uint32_t from_lead = form.lead(r);
      for (std::uint32_t i = lead; i < e; from_lead = form.next(from_lead, ++i)) ASSERT_EQ(from_lead, want.cells[i]);
    }
  });
  std::vector<std::uint32_t> each;
  for (std::size_t r = 0; r < rays.ray_count(); ++r) rays.for_each_cell(r, [&](std::uint32_t c) { each.push_back(c); });
  EXPECT_EQ(each, want.cells);
}

TEST(RayCells, TraversalRaysTakeOneBytePerCellAndReadBackExactly) {
  const Lists l = traversal_rays(500, 3);
  const RayCells rays(l.cells, l.ray_begin);
  EXPECT_TRUE(rays.coded());
  expect_reads(rays, l);
  // A byte per cell, and per ray its begin, first and lead cells (4 bytes each).
  EXPECT_LE(rays.heap_bytes(), l.cells.size() + 12 * l.ray_begin.size() + 64);
}

TEST(RayCells, ManyDistinctStepsKeepTheViewPlain) {
  // 50 traversal rays, then rays of unrelated cells: more distinct steps than a byte names, so the
  // whole view switches to plain indices part way through building, and still reads back exactly.
  Lists l = traversal_rays(50, 4);
  l.ray_begin.pop_back();
  explore::Rng rng(5);
  for (int r = 0; r < 40; ++r) {
    l.ray_begin.push_back(static_cast<std::uint32_t>(l.cells.size()));
    for (std::size_t k = rng.index(20); k > 0; --k) l.cells.push_back(static_cast<std::uint32_t>(rng.index(1u << 30)));
  }
  l.ray_begin.push_back(static_cast<std::uint32_t>(l.cells.size()));
  const RayCells rays(l.cells, l.ray_begin);
  EXPECT_FALSE(rays.coded());
  expect_reads(rays, l);
}

TEST(RayCells, NoRaysAndEmptyRays) {
  const RayCells none;
  EXPECT_EQ(none.ray_count(), 0u);
  EXPECT_TRUE(none.empty());
  const RayCells empty({}, {0, 0, 0});
  EXPECT_EQ(empty.ray_count(), 2u);
  EXPECT_TRUE(empty.decoded().empty());
  expect_reads(RayCells({7}, {0, 0, 1, 1}), Lists{{7}, {0, 0, 1, 1}});
}

TEST(RayCells, CameraViewsAreCoded) {
  // The depth camera's views on a desk (the 3D training views) take six steps and are coded.
  const auto world = explore::generate_world(explore::GeneratorConfig("office_desk"), 7);
  for (const explore::Pose& pose : explore::sample_nodes(world, 3, 11)) {
    const explore::NodeView view = explore::compute_camera_view(world, pose, explore::CameraConfig{});
    EXPECT_TRUE(view.cells.coded());
    EXPECT_LT(view.heap_bytes(), 2 * view.cells.size());
  }
}

/// view_box by its definition: every cell of every ray added to the box.
explore::CellBox box_of_every_cell(const explore::GridGeometry& g, const explore::NodeView& view) {
  explore::CellBox box;
  for (std::size_t r = 0; r < view.ray_count(); ++r)
    view.cells.for_each_cell(r, [&](std::uint32_t c) { box.add(g, c); });
  return box;
}

/// view_box(g, view) equals its definition.
void expect_box_of_every_cell(const explore::GridGeometry& g, const explore::NodeView& view) {
  const explore::CellBox got = explore::view_box(g, view), want = box_of_every_cell(g, view);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(got.lo[k], want.lo[k]) << "axis " << k;
    EXPECT_EQ(got.hi[k], want.hi[k]) << "axis " << k;
  }
}

/// A view of hand-made rays (no hits).
explore::NodeView view_of(const Lists& l) {
  explore::NodeView view;
  view.cells = RayCells(l.cells, l.ray_begin);
  view.ray_hit.assign(l.ray_begin.size() - 1, 0);
  return view;
}

/// Rays on a 40 × 30 × 20 grid that step to face neighbours both ways along an axis (not straight).
Lists zigzag_rays(int rays, std::uint64_t seed) {
  explore::Rng rng(seed);
  const int stride[3] = {1, 40, 40 * 30}, size[3] = {40, 30, 20};
  Lists l;
  for (int r = 0; r < rays; ++r) {
    l.ray_begin.push_back(static_cast<std::uint32_t>(l.cells.size()));
    int c[3] = {20, 15, 10};
    for (std::size_t k = rng.index(40); k > 0; --k) {
      l.cells.push_back(static_cast<std::uint32_t>(c[0] * stride[0] + c[1] * stride[1] + c[2] * stride[2]));
      const std::size_t axis = rng.index(3);
      const int sign = rng.index(2) ? 1 : -1;
      if (c[axis] + sign >= 0 && c[axis] + sign < size[axis])
        c[axis] += sign;
      else
        c[axis] -= sign;
    }
  }
  l.ray_begin.push_back(static_cast<std::uint32_t>(l.cells.size()));
  return l;
}

TEST(RayCells, ViewBoxHoldsExactlyTheCellsOfEveryRay) {
  // view_box takes a straight coded ray's box from its ends and follows any other coded ray step by
  // step: the same box as adding every cell, for hand-made 3D rays, laser views, camera views and a
  // plain view.
  explore::GridGeometry g3;
  g3.width = 40, g3.height = 30, g3.depth = 20, g3.dims = 3;
  // Straight traversals (empty and one-cell rays among them), and rays that step both ways along an axis.
  for (std::uint64_t seed = 1; seed <= 20; ++seed)
    for (const Lists& l : {traversal_rays(30, seed), zigzag_rays(20, seed + 100)}) {
      const explore::NodeView view = view_of(l);
      ASSERT_TRUE(view.cells.coded());
      expect_box_of_every_cell(g3, view);
    }
  const auto world2d = explore::generate_world(explore::GeneratorConfig("block_world"), 3);
  explore::LaserConfig laser;
  laser.rays = 90;
  for (const explore::Pose& pose : explore::sample_nodes(world2d, 20, 5)) {
    const explore::NodeView view = explore::compute_node_view(world2d, pose, explore::SensorConfig{laser});
    ASSERT_TRUE(view.cells.coded());
    ASSERT_FALSE(explore::view_box(world2d.geometry, view).empty());
    expect_box_of_every_cell(world2d.geometry, view);
  }
  const auto world3d = explore::generate_world(explore::GeneratorConfig("office_desk"), 7);
  for (const explore::Pose& pose : explore::sample_nodes(world3d, 3, 11)) {
    const explore::NodeView view = explore::compute_camera_view(world3d, pose, explore::CameraConfig{});
    expect_box_of_every_cell(world3d.geometry, view);
  }
  Lists l = traversal_rays(50, 4);
  l.ray_begin.pop_back();
  explore::Rng rng(5);
  for (int r = 0; r < 40; ++r) {  // steps a byte cannot name: the plain form
    l.ray_begin.push_back(static_cast<std::uint32_t>(l.cells.size()));
    for (std::size_t k = rng.index(20); k > 0; --k)
      l.cells.push_back(static_cast<std::uint32_t>(rng.index(40 * 30 * 20)));
  }
  l.ray_begin.push_back(static_cast<std::uint32_t>(l.cells.size()));
  const explore::NodeView plain = view_of(l);
  ASSERT_FALSE(plain.cells.coded());
  expect_box_of_every_cell(g3, plain);
}

}  // namespace
