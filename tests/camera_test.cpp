// The depth camera: pixel rays against a hand-computed pinhole projection, the depth image of a known
// box scene, the node view's measurement semantics, and the 3D voxel traversal against brute force;
// the indexed traversal and the camera view built from it against the array form of Amanatides & Woo
// that the library used before it (reference_traverse_3d below) and its cell-by-cell view, bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <tuple>
#include <vector>

#include "explore/error.h"
#include "explore/core/rng.h"
#include "explore/sensor/camera.h"
#include "explore/sensor/sensor.h"
#include "explore/sensor/traversal.h"
#include "test_util.h"

namespace {

using explore::CameraConfig;
using explore::Pose;
using explore::Vec3;
using explore_test::kPi;

void expect_vec(const Vec3& a, const Vec3& b, double tol, const std::string& what) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[k], b[k], tol) << what << " component " << k;
}

TEST(Camera, PrincipalPointLooksAlongTheHeadingAndPitch) {
  CameraConfig c;
  expect_vec(explore::pixel_direction(c, Pose{}, c.cx, c.cy), {1, 0, 0}, 1e-12, "identity");
  Pose left{0, 0, kPi / 2};
  expect_vec(explore::pixel_direction(c, left, c.cx, c.cy), {0, 1, 0}, 1e-12, "heading 90 deg");
  Pose down{};
  down.pitch = kPi / 6;  // positive pitch looks down
  expect_vec(explore::pixel_direction(c, down, c.cx, c.cy), {std::cos(kPi / 6), 0, -std::sin(kPi / 6)}, 1e-12, "pitch");
  // One focal length to the right of the principal point is 45 degrees to the right (-y); below is -z.
  const double s = 1 / std::sqrt(2.0);
  expect_vec(explore::pixel_direction(c, Pose{}, c.cx + c.fx, c.cy), {s, -s, 0}, 1e-12, "right");
  expect_vec(explore::pixel_direction(c, Pose{}, c.cx, c.cy + c.fy), {s, 0, -s}, 1e-12, "down");
}

TEST(Camera, PixelRaysMatchAHandComputedProjection) {
  // Project world points by hand (world -> body with R^T, body -> optical (x_o, y_o, z_o) = (-y_b, -z_b,
  // x_b), u = fx x_o / z_o + cx) and check that the pixel's ray passes through the point.
  CameraConfig c;
  c.fx = 500, c.fy = 480, c.cx = 310.2, c.cy = 245.7;
  explore::Rng rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    Pose p;
    p.x = rng.uniform(-2, 2), p.y = rng.uniform(-2, 2), p.z = rng.uniform(0, 2);
    p.heading = rng.uniform(-kPi, kPi), p.pitch = rng.uniform(-0.8, 0.8), p.roll = rng.uniform(-0.3, 0.3);
    const auto R = explore::pose_rotation(p);
    // A point in front of the camera: body-frame coordinates, then to the world.
    const Vec3 b{rng.uniform(0.5, 4), rng.uniform(-1, 1), rng.uniform(-1, 1)};
    const Vec3 w{p.x + R[0] * b[0] + R[1] * b[1] + R[2] * b[2], p.y + R[3] * b[0] + R[4] * b[1] + R[5] * b[2],
                 p.z + R[6] * b[0] + R[7] * b[1] + R[8] * b[2]};
    // By hand, from the world point: d = R^T (w - t).
    const Vec3 d{w[0] - p.x, w[1] - p.y, w[2] - p.z};
    const double xb = R[0] * d[0] + R[3] * d[1] + R[6] * d[2];
    const double yb = R[1] * d[0] + R[4] * d[1] + R[7] * d[2];
    const double zb = R[2] * d[0] + R[5] * d[1] + R[8] * d[2];
    const double u = c.fx * (-yb) / xb + c.cx, v = c.fy * (-zb) / xb + c.cy;
    const Vec3 ray = explore::pixel_direction(c, p, u, v);
    const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    expect_vec(ray, {d[0] / n, d[1] / n, d[2] / n}, 1e-9, "trial " + std::to_string(trial));
  }
}

/// 2 m cube at 5 cm; a box 0.2 m deep, 0.4 m wide and high, whose front face is the plane x = 1.5.
explore::World box_scene() {
  auto w = explore_test::free_world_3d(40, 40, 40, 0.05);
  explore_test::fill_box(w, 1.5, 0.8, 0.8, 1.7, 1.2, 1.2);
  return w;
}

TEST(Camera, DepthImageOfABoxIsItsFrontPlane) {
  const auto world = box_scene();
  CameraConfig c;                    // Kinect defaults: 640 x 480, f = 525
  const Pose p{0.5, 1.0, 0.0, 1.0};  // 1 m in front of the box face, looking along +x
  const auto img = explore::render_depth_image(world, p, c);
  ASSERT_EQ(img.width, 640);
  ASSERT_EQ(img.height, 480);
  // The face spans y, z in [0.8, 1.2] at 1 m: u, v within cx, cy ± 0.2 · 525 = ± 105 pixels.
  int inside = 0, outside = 0;
  for (int v = 0; v < c.height; ++v)
    for (int u = 0; u < c.width; ++u) {
      const double du = std::abs(u - c.cx), dv = std::abs(v - c.cy);
      if (du < 100 && dv < 100) {
        ASSERT_NEAR(img.at(u, v), 1.0, 1e-5) << "pixel " << u << ", " << v;
        ++inside;
      } else if (du > 110 || dv > 110) {
        ASSERT_EQ(img.at(u, v), 0.0f) << "pixel " << u << ", " << v << " sees nothing";
        ++outside;
      }
    }
  EXPECT_GT(inside, 30000);
  EXPECT_GT(outside, 200000);
  // Back-projected points lie on the face.
  const auto points = explore::depth_to_points(img, p, c);
  ASSERT_GT(points.size(), 30000u);
  for (const auto& q : points) {
    ASSERT_NEAR(q[0], 1.5, 1e-5);
    ASSERT_GE(q[1], 0.8 - 1e-6);
    ASSERT_LE(q[1], 1.2 + 1e-6);
    ASSERT_GE(q[2], 0.8 - 1e-6);
    ASSERT_LE(q[2], 1.2 + 1e-6);
  }
}

TEST(Camera, RangeLimitsGiveNoReturn) {
  const auto world = box_scene();
  CameraConfig c;
  c.max_range = 0.9;  // the box is 1 m away
  const auto far = explore::render_depth_image(world, Pose{0.5, 1.0, 0.0, 1.0}, c);
  EXPECT_EQ(*std::max_element(far.depth.begin(), far.depth.end()), 0.0f);
  c = CameraConfig{};
  const auto near = explore::render_depth_image(world, Pose{1.2, 1.0, 0.0, 1.0}, c);  // 0.3 m < min_range
  EXPECT_EQ(near.at(320, 240), 0.0f);
}

TEST(Camera, NodeViewMeasuresFreeSpaceUpToTheBoxAndWalksBeyond) {
  const auto world = box_scene();
  CameraConfig c;
  const Pose p{0.5, 1.0, 0.0, 1.0};
  const auto view = explore::compute_camera_view(world, p, c);
  ASSERT_EQ(view.ray_count(), 80u * 60u);
  const auto& g = world.geometry;
  int hits = 0;
  for (std::size_t r = 0; r < view.ray_count(); ++r) {
    if (!view.ray_has_hit(r)) {
      EXPECT_EQ(view.free_end(r), view.ray_end(r));  // the ray ran to max range or the border
      continue;
    }
    ++hits;
    int cx, cy, cz;
    g.coords(view.cells.at(view.ray_hit[r]), cx, cy, cz);
    EXPECT_EQ(cx, 30) << "the hit voxel is on the face x = 1.5";
    std::uint32_t i = view.ray_begin(r);
    view.cells.for_each_cell(r, [&](std::uint32_t cell) {
      if (i++ < view.ray_hit[r]) {
        EXPECT_EQ(world.cells[cell], explore::CellState::Free);
      }
    });
    EXPECT_GT(view.ray_end(r), view.ray_hit[r] + 1) << "cells beyond the hit stay in the view for the metrics";
  }
  // Rays hitting the face: pixel blocks within ± 105 px of the centre, 8 px apart: about 26 x 26.
  EXPECT_GT(hits, 24 * 24);
  EXPECT_LT(hits, 28 * 28);
  // Hit cells are exactly the face voxels that rays reach; free cells never include a hit cell.
  const auto measured = view.measured_cells(g.size());
  EXPECT_EQ(measured.hit, view.hit_cells);
  for (std::uint32_t h : view.hit_cells)
    EXPECT_FALSE(std::binary_search(measured.free.begin(), measured.free.end(), h));
}

TEST(Camera, TooNearSurfaceMarksNothing) {
  const auto world = box_scene();
  const auto view = explore::compute_camera_view(world, Pose{1.2, 1.0, 0.0, 1.0}, CameraConfig{});
  std::size_t center = 30 * 80 + 40;  // ray (40, 30): the image centre
  ASSERT_FALSE(view.ray_has_hit(center));
  EXPECT_EQ(view.free_end(center), view.ray_begin(center));
  EXPECT_TRUE(view.hit_cells.empty());
}

TEST(Camera, SensorDispatchRefusesTheWrongSensor) {
  const auto world3d = box_scene();
  EXPECT_THROW(explore::compute_node_view(world3d, Pose{0.5, 1.0, 0.0, 1.0}, explore::LaserConfig{}),
               explore::InputError);
  const auto world2d = explore_test::free_world(10, 10);
  EXPECT_THROW(explore::compute_node_view(world2d, Pose{5, 5, 0}, CameraConfig{}), explore::InputError);
  CameraConfig bad;
  bad.stride = 0;
  EXPECT_THROW(explore::validate(bad, "sensor.camera."), explore::InputError);
  bad = CameraConfig{};
  bad.max_range = 0.2;
  try {
    explore::validate(bad, "sensor.camera.");
    FAIL() << "max_range below min_range accepted";
  } catch (const explore::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sensor.camera.max_range"), std::string::npos) << e.what();
  }
}

// --- 3D traversal against brute force (slab clipping of the segment against every voxel box) -------

using Voxels = std::vector<std::tuple<int, int, int>>;

TEST(Traversal3d, MatchesBruteForceOnRandomRays) {
  explore::Rng rng(77);
  int checked = 0;
  for (int trial = 0; trial < 300; ++trial) {
    explore::GridGeometry g;
    g.width = static_cast<int>(rng.integer(2, 14));
    g.height = static_cast<int>(rng.integer(2, 14));
    g.depth = static_cast<int>(rng.integer(2, 14));
    g.dims = 3;
    g.resolution = rng.uniform(0.05, 1.0);
    g.origin_x = rng.uniform(-3, 3), g.origin_y = rng.uniform(-3, 3), g.origin_z = rng.uniform(-3, 3);
    const double o[3] = {g.origin_x + rng.uniform(0.01, 0.99) * g.extent_x(),
                         g.origin_y + rng.uniform(0.01, 0.99) * g.extent_y(),
                         g.origin_z + rng.uniform(0.01, 0.99) * g.extent_z()};
    double d[3] = {rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
    if (trial % 10 == 0) d[trial % 3] = 0;  // axis-parallel components
    const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    for (double& x : d) x /= n;
    const double length = rng.uniform(0.1, 2.0) * g.diagonal();
    Voxels got;
    std::vector<double> entries;
    explore::traverse_ray_3d(g, o[0], o[1], o[2], d[0], d[1], d[2], length, [&](int x, int y, int z, double t) {
      got.emplace_back(x, y, z);
      entries.push_back(t);
      return got.size() < 100000;
    });
    struct Hit {
      double t0;
      int x, y, z;
    };
    std::vector<Hit> hits;
    const double lo[3] = {g.origin_x, g.origin_y, g.origin_z};
    for (int z = 0; z < g.depth; ++z)
      for (int y = 0; y < g.height; ++y)
        for (int x = 0; x < g.width; ++x) {
          double t0 = 0, t1 = length;
          const int c[3] = {x, y, z};
          for (int k = 0; k < 3; ++k) {
            const double a = lo[k] + c[k] * g.resolution, b = a + g.resolution;
            if (d[k] == 0) {
              if (o[k] < a || o[k] > b) t1 = -1;
              continue;
            }
            double ta = (a - o[k]) / d[k], tb = (b - o[k]) / d[k];
            if (ta > tb) std::swap(ta, tb);
            t0 = std::max(t0, ta);
            t1 = std::min(t1, tb);
          }
          if (t1 - t0 > 1e-9) hits.push_back({t0, x, y, z});
        }
    std::sort(hits.begin(), hits.end(), [](const Hit& a, const Hit& b) { return a.t0 < b.t0; });
    Voxels want;
    for (const auto& h : hits) want.emplace_back(h.x, h.y, h.z);
    ASSERT_EQ(got, want) << "trial " << trial;
    for (std::size_t i = 0; i < hits.size(); ++i)
      ASSERT_NEAR(entries[i], hits[i].t0, 1e-9) << "entry distance, trial " << trial;
    checked += static_cast<int>(want.size());
  }
  EXPECT_GT(checked, 1000);  // voxels compared over all trials
}

/// The 3D traversal as the library had it before traverse_ray_3d_indexed (the axes' state in arrays,
/// coordinates recomputed and bounds checked per voxel): the reference for the same voxels, entry
/// distances and choice of axis on ties.
template <class Visit>
void reference_traverse_3d(const explore::GridGeometry& g, double x, double y, double z, double dx, double dy,
                           double dz, double length, Visit&& visit) {
  const double gx = g.to_grid_x(x), gy = g.to_grid_y(y), gz = g.to_grid_z(z);
  const double max_t = length / g.resolution;
  int c[3] = {static_cast<int>(std::floor(gx)), static_cast<int>(std::floor(gy)), static_cast<int>(std::floor(gz))};
  if (!g.contains(c[0], c[1], c[2])) return;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double o[3] = {gx, gy, gz}, d[3] = {dx, dy, dz};
  int step[3];
  double delta[3], next[3];
  for (int k = 0; k < 3; ++k) {
    step[k] = d[k] > 0 ? 1 : -1;
    delta[k] = d[k] != 0 ? std::abs(1.0 / d[k]) : kInf;
    next[k] = d[k] != 0 ? (d[k] > 0 ? (c[k] + 1 - o[k]) : (o[k] - c[k])) * delta[k] : kInf;
  }
  double t = 0.0;
  for (;;) {
    if (!visit(c[0], c[1], c[2], t * g.resolution)) return;
    const int k = next[0] < next[1] ? (next[0] < next[2] ? 0 : 2) : (next[1] < next[2] ? 1 : 2);
    t = next[k];
    next[k] += delta[k];
    c[k] += step[k];
    if (t >= max_t || !g.contains(c[0], c[1], c[2])) return;
  }
}

/// A random grid and ray for the traversal tests; every fourth ray starts on a voxel corner and runs
/// along a diagonal, so that the axes tie.
struct RandomRay {
  explore::GridGeometry g;
  double o[3], d[3], length;
};
RandomRay random_ray(explore::Rng& rng, int trial) {
  RandomRay r;
  explore::GridGeometry& g = r.g;
  g.width = static_cast<int>(rng.integer(2, 20));
  g.height = static_cast<int>(rng.integer(2, 20));
  g.depth = static_cast<int>(rng.integer(2, 20));
  g.dims = 3;
  g.resolution = trial % 4 == 0 ? 0.25 : rng.uniform(0.05, 1.0);
  g.origin_x = rng.uniform(-3, 3), g.origin_y = rng.uniform(-3, 3), g.origin_z = rng.uniform(-3, 3);
  const double f[3] = {rng.uniform(0.01, 0.99), rng.uniform(0.01, 0.99), rng.uniform(0.01, 0.99)};
  r.o[0] = g.origin_x + f[0] * g.extent_x(), r.o[1] = g.origin_y + f[1] * g.extent_y(),
  r.o[2] = g.origin_z + f[2] * g.extent_z();
  for (double& x : r.d) x = rng.uniform(-1, 1);
  if (trial % 4 == 0) {  // a corner, and equal components: the traversal's choice of axis ties
    r.o[0] = g.origin_x + 2 * g.resolution, r.o[1] = g.origin_y + 2 * g.resolution, r.o[2] = g.origin_z + g.resolution;
    r.d[0] = 1, r.d[1] = trial % 8 == 0 ? 1 : -1, r.d[2] = trial % 16 == 0 ? 0 : 1;
  }
  if (trial % 10 == 1) r.d[trial % 3] = 0;  // axis-parallel components
  const double n = std::sqrt(r.d[0] * r.d[0] + r.d[1] * r.d[1] + r.d[2] * r.d[2]);
  for (double& x : r.d) x /= n;
  r.length = rng.uniform(0.1, 2.0) * g.diagonal();
  return r;
}

TEST(Traversal3d, IndexedFormGivesTheSameVoxelsEntriesAndFaces) {
  explore::Rng rng(78);
  std::size_t voxels = 0, ties = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const RandomRay r = random_ray(rng, trial);
    std::vector<std::uint32_t> want;
    std::vector<double> want_t;
    reference_traverse_3d(r.g, r.o[0], r.o[1], r.o[2], r.d[0], r.d[1], r.d[2], r.length,
                          [&](int x, int y, int z, double t) {
                            want.push_back(r.g.index(x, y, z));
                            want_t.push_back(t);
                            return true;
                          });
    std::vector<std::uint32_t> got;
    std::vector<double> got_t;
    std::vector<int> faces;
    explore::traverse_ray_3d_indexed(r.g, r.o[0], r.o[1], r.o[2], r.d[0], r.d[1], r.d[2], r.length,
                                     [&](std::uint32_t index, double t, int face) {
                                       got.push_back(index);
                                       got_t.push_back(t);
                                       faces.push_back(face);
                                       return true;
                                     });
    ASSERT_EQ(got, want) << "trial " << trial;
    for (std::size_t i = 0; i < want.size(); ++i) {
      ASSERT_EQ(std::memcmp(&got_t[i], &want_t[i], sizeof(double)), 0) << "entry distance " << i << ", trial " << trial;
      if (i == 0) {
        ASSERT_EQ(faces[i], -1);
        continue;
      }
      // The face names the step from the voxel before: axis k, down when odd.
      const std::uint32_t stride[3] = {1u, static_cast<std::uint32_t>(r.g.width),
                                       static_cast<std::uint32_t>(r.g.width * r.g.height)};
      const int k = faces[i] / 2;
      ASSERT_TRUE(faces[i] >= 0 && faces[i] < 6) << "trial " << trial;
      ASSERT_EQ(got[i] - got[i - 1], faces[i] % 2 ? 0u - stride[k] : stride[k]) << "voxel " << i << ", trial " << trial;
      ties += got_t[i] == got_t[i - 1];
    }
    // A visitor that stops: the same prefix.
    std::size_t seen = 0;
    explore::traverse_ray_3d_indexed(r.g, r.o[0], r.o[1], r.o[2], r.d[0], r.d[1], r.d[2], r.length,
                                     [&](std::uint32_t, double) { return ++seen < 3; });
    ASSERT_EQ(seen, std::min<std::size_t>(3, want.size()));
    voxels += want.size();
  }
  EXPECT_GT(voxels, 10000u);
  EXPECT_GT(ties, 100u) << "rays whose axes tie must be among the trials";
}

TEST(Camera, ViewFromTheIndexedTraversalEqualsTheCellByCellView) {
  // compute_camera_view against the view built the plain way: reference_traverse_3d and one push per voxel.
  explore::World world = explore_test::free_world_3d(50, 40, 25, 0.08);
  explore_test::fill_box(world, 1.5, 1.0, 0.0, 2.5, 2.0, 0.7);
  explore_test::fill_box(world, 3.6, 0.0, 0.0, 3.8, 3.2, 2.0);
  explore_test::fill_box(world, 0.0, 0.0, 0.0, 4.0, 0.5, 2.0, explore::CellState::Outside);
  CameraConfig c;
  c.stride = 12;
  c.min_range = 0.3;
  const std::vector<Pose> poses = {
      {0.6, 1.5, 0.2, 1.0}, {3.0, 2.8, -2.6, 1.3, 0.4}, {1.9, 1.5, 1.0, 1.0, 1.2}};  // x, y, heading, z, pitch
  for (const Pose& pose : poses) {
    const explore::NodeView got = explore::compute_camera_view(world, pose, c);
    explore::NodeView want;
    explore::RayCells::Builder rays;
    for (int j = 0; j < c.rays_y(); ++j)
      for (int i = 0; i < c.rays_x(); ++i) {
        const Vec3 d = explore::pixel_direction(c, pose, c.pixel_u(i), c.pixel_v(j));
        const std::uint32_t begin = rays.begin_ray();
        std::uint32_t hit = UINT32_MAX;
        double hit_t = 0;
        reference_traverse_3d(world.geometry, pose.x, pose.y, pose.z, d[0], d[1], d[2], c.max_range,
                              [&](int x, int y, int z, double t) {
                                const std::uint32_t idx = world.geometry.index(x, y, z);
                                if (world.cells[idx] == explore::CellState::Outside) return false;
                                if (hit == UINT32_MAX && world.cells[idx] == explore::CellState::Occupied)
                                  hit = rays.size(), hit_t = t;
                                rays.push(idx);
                                return true;
                              });
        const bool too_near = hit != UINT32_MAX && hit_t < c.min_range;
        want.ray_hit.push_back(too_near || hit == UINT32_MAX ? rays.size() : hit);
        want.ray_free_end.push_back(too_near ? begin : hit == UINT32_MAX ? rays.size() : hit);
      }
    want.cells = rays.finish();
    want.collect_hit_cells();
    ASSERT_GT(want.cells.size(), 1000u);
    EXPECT_EQ(got.cells.decoded(), want.cells.decoded());
    ASSERT_EQ(got.cells.ray_count(), want.cells.ray_count());
    for (std::size_t r = 0; r < want.cells.ray_count(); ++r) {
      ASSERT_EQ(got.cells.begin(r), want.cells.begin(r)) << "ray " << r;
      ASSERT_EQ(got.cells.lead_position(r), want.cells.lead_position(r)) << "ray " << r;
    }
    EXPECT_EQ(got.cells.coded(), want.cells.coded());
    EXPECT_EQ(got.cells.heap_bytes(), want.cells.heap_bytes());
    EXPECT_EQ(got.ray_hit, want.ray_hit);
    EXPECT_EQ(got.ray_free_end, want.ray_free_end);
    EXPECT_EQ(got.hit_cells, want.hit_cells);
  }
}

}  // namespace
