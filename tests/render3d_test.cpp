// Pictures of 3D episodes (eval/render3d): image layout, coverage colours, belief shading, the fixed
// viewpoint, and error handling. Worlds and instances are built by hand.
#include <cairo.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "explore/error.h"
#include "explore/report/render3d.h"
#include "test_util.h"

namespace explore {
namespace {

using explore_test::TempDir;

// A 20 × 16 × 12 grid of 0.1 m voxels: floor layer cz = 0 Outside, a solid box in the middle.
constexpr int kW = 20, kH = 16, kD = 12;
constexpr int kBox[3][2] = {{7, 12}, {5, 10}, {1, 5}};  // inclusive voxel ranges along x, y, z

bool in_box(int cx, int cy, int cz) {
  return cx >= kBox[0][0] && cx <= kBox[0][1] && cy >= kBox[1][0] && cy <= kBox[1][1] && cz >= kBox[2][0] &&
         cz <= kBox[2][1];
}

std::shared_ptr<World> box_world() {
  auto w = std::make_shared<World>();
  auto& g = w->geometry;
  g.width = kW, g.height = kH, g.depth = kD, g.resolution = 0.1, g.dims = 3;
  g.origin_x = -1.0, g.origin_y = 0.5, g.origin_z = 0.0;  // not at the origin, to catch frame mix-ups
  w->cells.assign(g.size(), CellState::Free);
  for (int cz = 0; cz < kD; ++cz)
    for (int cy = 0; cy < kH; ++cy)
      for (int cx = 0; cx < kW; ++cx) {
        CellState& c = w->cells[g.index(cx, cy, cz)];
        if (cz == 0)
          c = CellState::Outside;
        else if (in_box(cx, cy, cz))
          c = CellState::Occupied;
      }
  w->source = "hand-built box";
  return w;
}

/// Eight nodes on a ring around the box, looking at it. Node 0 covers every object voxel, node 1
/// none, node 2 the voxels with cx < 10, the others one voxel each.
ProblemInstance box_instance() {
  ProblemInstance inst;
  auto world = box_world();
  const auto& g = world->geometry;
  for (std::uint32_t i = 0; i < world->cells.size(); ++i)
    if (world->cells[i] == CellState::Occupied) inst.object_cells.push_back(i);
  const double cx = g.origin_x + 1.0, cy = g.origin_y + 0.8;
  for (int k = 0; k < 8; ++k) {
    Pose p;
    const double a = 2 * M_PI * k / 8;
    p.x = cx + 0.8 * std::cos(a);
    p.y = cy + 0.8 * std::sin(a);
    p.z = 0.8;
    p.heading = a + M_PI;
    p.pitch = 0.4;
    inst.nodes.push_back(p);
  }
  inst.object_hits.resize(inst.nodes.size());
  for (std::uint32_t id = 0; id < inst.object_cells.size(); ++id) {
    inst.object_hits[0].push_back(id);
    int x, y, z;
    g.coords(inst.object_cells[id], x, y, z);
    if (x < 10) inst.object_hits[2].push_back(id);
  }
  for (std::size_t n = 3; n < inst.nodes.size(); ++n) inst.object_hits[n].push_back(static_cast<std::uint32_t>(n));
  inst.coverable = inst.object_cells.size();
  inst.world = world;
  inst.label = "box";
  return inst;
}

Snapshot snapshot(const ProblemInstance& inst, int step, std::vector<int> path, float box_p, float rest_p) {
  Snapshot s;
  s.step = step;
  s.path = std::move(path);
  const auto& g = inst.world->geometry;
  s.probability.assign(g.size(), rest_p);
  for (std::uint32_t id : inst.object_cells) s.probability[id] = box_p;
  return s;
}

/// A PNG read back as 0xRRGGBB pixels.
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint32_t> px;
  std::uint32_t at(int x, int y) const { return px[static_cast<std::size_t>(y) * width + x] & 0xFFFFFF; }
};

Image read_png(const std::string& path) {
  cairo_surface_t* s = cairo_image_surface_create_from_png(path.c_str());
  Image img;
  if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(s);
    ADD_FAILURE() << "cannot read " << path;
    return img;
  }
  img.width = cairo_image_surface_get_width(s);
  img.height = cairo_image_surface_get_height(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      img.px.push_back(reinterpret_cast<const std::uint32_t*>(data + static_cast<std::size_t>(y) * stride)[x]);
  cairo_surface_destroy(s);
  return img;
}

int red(std::uint32_t p) { return (p >> 16) & 255; }
int green(std::uint32_t p) { return (p >> 8) & 255; }
int blue(std::uint32_t p) { return p & 255; }

/// Shaded voxel grey (belief voxels, uncovered objects): neutral, neither white nor black.
bool is_grey(std::uint32_t p) {
  return std::abs(red(p) - green(p)) <= 3 && std::abs(green(p) - blue(p)) <= 3 && red(p) >= 60 && red(p) <= 235;
}
bool is_green(std::uint32_t p) { return green(p) >= 40 && green(p) >= 1.6 * std::max(red(p), blue(p)); }
/// The floor (Outside voxels): pale blue-grey, bluer than it is red.
bool is_floor(std::uint32_t p) { return blue(p) > red(p) + 8 && red(p) > 180; }

struct Counts {
  int grey = 0, green = 0, floor = 0;
};

Counts count_panel(const Image& img, std::size_t column, int row) {
  const Snapshot3dLayout layout;
  Counts c;
  for (int y = layout.panel_y(row); y < layout.panel_y(row) + layout.panel_height; ++y)
    for (int x = layout.panel_x(column); x < layout.panel_x(column) + layout.panel_width; ++x) {
      const std::uint32_t p = img.at(x, y);
      c.grey += is_grey(p);
      c.green += is_green(p);
      c.floor += is_floor(p);
    }
  return c;
}

TEST(Render3d, WritesPngWithLayoutDimensions) {
  TempDir dir("render3d_size");
  const ProblemInstance inst = box_instance();
  const std::vector<Snapshot> snaps = {snapshot(inst, 0, {0}, 0.5f, 0.5f), snapshot(inst, 2, {0, 3, 4}, 0.95f, 0.2f),
                                       snapshot(inst, 5, {0, 3, 4, 5, 6, 7}, 0.95f, 0.2f)};
  const std::string png = dir.file("snap.png");
  draw_snapshots_3d(inst, snaps, "box world", png);
  const Image img = read_png(png);
  const Snapshot3dLayout layout;
  EXPECT_EQ(img.width, layout.image_width(3));
  EXPECT_EQ(img.height, layout.image_height());
  EXPECT_EQ(layout.panel_width, 360);
  EXPECT_EQ(layout.panel_height, 300);
  EXPECT_FALSE(explore_test::fs::exists(png + ".tmp.png"));
}

TEST(Render3d, CoveragePanelColoursCoveredGreenAndUncoveredGrey) {
  TempDir dir("render3d_cov");
  const ProblemInstance inst = box_instance();
  // Column 0: node 0 covers everything; column 1: node 1 covers nothing; column 2: node 2 covers cx < 10.
  const std::vector<Snapshot> snaps = {snapshot(inst, 0, {0}, 0.5f, 0.5f), snapshot(inst, 0, {1}, 0.5f, 0.5f),
                                       snapshot(inst, 1, {1, 2}, 0.5f, 0.5f)};
  const std::string png = dir.file("cov.png");
  draw_snapshots_3d(inst, snaps, "coverage", png);
  const Image img = read_png(png);
  const Counts all = count_panel(img, 0, 1), none = count_panel(img, 1, 1), half = count_panel(img, 2, 1);
  EXPECT_GT(all.green, 3000);
  EXPECT_EQ(all.grey, 0);
  EXPECT_GT(none.grey, 3000);
  EXPECT_EQ(none.green, 0);
  // The box is seen the same way in every column: the same number of object pixels.
  EXPECT_NEAR(all.green, none.grey, 0.02 * none.grey);
  EXPECT_GT(half.green, 500);
  EXPECT_GT(half.grey, 500);
  EXPECT_NEAR(half.green + half.grey, none.grey, 0.05 * none.grey);
  // The floor is drawn, and is not counted as object.
  EXPECT_GT(all.floor, 5000);
}

TEST(Render3d, BeliefPanelShadesOnlyVoxelsAboveThreshold) {
  TempDir dir("render3d_belief");
  const ProblemInstance inst = box_instance();
  // Column 0: nothing above 0.8 (the box exactly at 0.8: not occupied, the rule is p > 0.8);
  // column 1: the box at 0.95.
  const std::vector<Snapshot> snaps = {snapshot(inst, 0, {0}, 0.8f, 0.3f), snapshot(inst, 1, {0, 3}, 0.95f, 0.3f)};
  const std::string png = dir.file("belief.png");
  draw_snapshots_3d(inst, snaps, "belief", png);
  const Image img = read_png(png);
  const Counts empty = count_panel(img, 0, 0), full = count_panel(img, 1, 0);
  EXPECT_EQ(empty.grey, 0);
  EXPECT_GT(empty.floor, 5000);
  EXPECT_GT(full.grey, 3000);
  EXPECT_EQ(full.green, 0);

  // The threshold parameter is honoured: with 0.9, p = 0.95 is occupied, with 0.97 it is not.
  draw_snapshots_3d(inst, {snaps[1]}, "belief", png, 0.97);
  EXPECT_EQ(count_panel(read_png(png), 0, 0).grey, 0);
  draw_snapshots_3d(inst, {snaps[1]}, "belief", png, 0.9);
  EXPECT_GT(count_panel(read_png(png), 0, 0).grey, 3000);
}

TEST(Render3d, CameraProjectsObjectCentreToPanelCentre) {
  const ProblemInstance inst = box_instance();
  const auto& g = inst.world->geometry;
  std::array<double, 3> lo, hi;
  object_bounds_3d(inst, lo, hi);
  EXPECT_NEAR(lo[0], g.origin_x + kBox[0][0] * g.resolution, 1e-9);
  EXPECT_NEAR(hi[0], g.origin_x + (kBox[0][1] + 1) * g.resolution, 1e-9);
  EXPECT_NEAR(lo[1], g.origin_y + kBox[1][0] * g.resolution, 1e-9);
  EXPECT_NEAR(hi[2], g.origin_z + (kBox[2][1] + 1) * g.resolution, 1e-9);

  const ViewCamera3d cam = snapshot_camera_3d(inst, 360, 300);
  const double mx = (lo[0] + hi[0]) / 2, my = (lo[1] + hi[1]) / 2, mz = (lo[2] + hi[2]) / 2;
  double u = -1, v = -1;
  ASSERT_TRUE(cam.project(mx, my, mz, u, v));
  EXPECT_NEAR(u, 180.0, 1.0);
  EXPECT_NEAR(v, 150.0, 1.0);
  // Looking down from above, from the −y side; +x runs to the right, +z up the image.
  EXPECT_GT(cam.eye[2], mz);
  EXPECT_LT(cam.eye[1], my);
  double u2, v2;
  ASSERT_TRUE(cam.project(mx + 0.1, my, mz, u2, v2));
  EXPECT_GT(u2, u);
  ASSERT_TRUE(cam.project(mx, my, mz + 0.1, u2, v2));
  EXPECT_LT(v2, v);
  // Every corner of the box and every node lies inside the panel.
  for (int c = 0; c < 8; ++c) {
    ASSERT_TRUE(cam.project(c & 1 ? hi[0] : lo[0], c & 2 ? hi[1] : lo[1], c & 4 ? hi[2] : lo[2], u, v));
    EXPECT_GT(u, 0);
    EXPECT_LT(u, 360);
    EXPECT_GT(v, 0);
    EXPECT_LT(v, 300);
  }
  for (const Pose& n : inst.nodes) {
    ASSERT_TRUE(cam.project(n.x, n.y, n.z, u, v));
    EXPECT_GT(u, 0);
    EXPECT_LT(u, 360);
    EXPECT_GT(v, 0);
    EXPECT_LT(v, 300);
  }
  // The pixel ray through a projected point passes through that point.
  ASSERT_TRUE(cam.project(hi[0], lo[1], hi[2], u, v));
  const auto d = cam.ray(u, v);
  const double p[3] = {hi[0] - cam.eye[0], lo[1] - cam.eye[1], hi[2] - cam.eye[2]};
  const double len = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(d[k], p[k] / len, 1e-9);
  // The same viewpoint for every call.
  const ViewCamera3d again = snapshot_camera_3d(inst, 360, 300);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(cam.eye[k], again.eye[k]);
}

TEST(Render3d, RejectsNon3dInstanceAndUnwritablePath) {
  TempDir dir("render3d_err");
  ProblemInstance inst = box_instance();
  const std::vector<Snapshot> snaps = {snapshot(inst, 0, {0}, 0.95f, 0.5f)};

  const std::string missing_dir = dir.file("no_such_dir") + "/snap.png";
  try {
    draw_snapshots_3d(inst, snaps, "t", missing_dir);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(missing_dir), std::string::npos) << e.what();
  }

  ProblemInstance flat = inst;
  auto w2 = std::make_shared<World>(*inst.world);
  w2->geometry.dims = 2;
  flat.world = w2;
  EXPECT_THROW(draw_snapshots_3d(flat, snaps, "t", dir.file("flat.png")), InputError);
  EXPECT_FALSE(explore_test::fs::exists(dir.file("flat.png")));
  ProblemInstance no_world = inst;
  no_world.world.reset();
  EXPECT_THROW(draw_snapshots_3d(no_world, snaps, "t", dir.file("none.png")), InputError);

  // A snapshot that does not match the grid is a bug, not an input error.
  std::vector<Snapshot> bad = snaps;
  bad[0].probability.pop_back();
  EXPECT_THROW(draw_snapshots_3d(inst, bad, "t", dir.file("bad.png")), std::logic_error);
}

}  // namespace
}  // namespace explore
