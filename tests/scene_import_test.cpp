// Scene import (io/scene_import.h): exact mesh voxelisation checked against an independent exact
// test (Open3D's port of Akenine-Möller's tribox3) and against sampling and distance bounds; meshes
// (PLY, OBJ, STL), clouds (PLY, PCD ascii / binary_compressed, organised with NaNs) and OctoMap trees
// (.bt, .ot) written here and loaded; the up-axis rotations; bad input; and the real PCL scans from
// scripts/fetch-test-data.sh (skipped with a message when they are not in the cache).
#include "explore/io/scene_import.h"

#include <gtest/gtest.h>
#include <octomap/OcTree.h>
#include <open3d/geometry/IntersectionTest.h>
#include <open3d/geometry/PointCloud.h>
#include <open3d/io/PointCloudIO.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "explore/error.h"
#include "explore/core/rng.h"
#include "test_util.h"

#ifndef EXPLORE_DATA_CACHE
#define EXPLORE_DATA_CACHE EXPLORE_SOURCE_DIR "/.cache/data"
#endif

namespace {

using explore::CellState;
using explore::GridGeometry;
using explore::InputError;
using explore::SceneImportConfig;
using explore::SceneInfo;
using explore::World;
using explore_test::TempDir;
using explore_test::write_text;
using Vec3 = std::array<double, 3>;
using Tri = std::array<int, 3>;

// ----------------------------------------------------------------------------------------------------
// Independent geometry for the brute-force checks.

Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

double point_segment_distance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = sub(b, a);
  const double len2 = dot(ab, ab);
  double t = len2 > 0 ? dot(sub(p, a), ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const Vec3 q{a[0] + t * ab[0], a[1] + t * ab[1], a[2] + t * ab[2]};
  const Vec3 d = sub(p, q);
  return std::sqrt(dot(d, d));
}

/// Distance from p to the (possibly degenerate) triangle abc: the plane distance when p projects
/// inside, else the nearest edge.
double point_triangle_distance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  double best =
      std::min({point_segment_distance(p, a, b), point_segment_distance(p, b, c), point_segment_distance(p, c, a)});
  const Vec3 n = cross(sub(b, a), sub(c, a));
  const double n2 = dot(n, n);
  if (n2 > 1e-20) {
    const double s = dot(sub(p, a), n) / n2;
    const Vec3 q{p[0] - s * n[0], p[1] - s * n[1], p[2] - s * n[2]};
    // Inside iff q is on the inner side of all three edges.
    const bool inside = dot(cross(sub(b, a), sub(q, a)), n) >= 0 && dot(cross(sub(c, b), sub(q, b)), n) >= 0 &&
                        dot(cross(sub(a, c), sub(q, c)), n) >= 0;
    if (inside) best = std::min(best, std::abs(s) * std::sqrt(n2));
  }
  return best;
}

/// Exact overlap of the segment ab with the closed box [lo, hi] (slab clipping).
bool segment_box(const Vec3& a, const Vec3& b, const Vec3& lo, const Vec3& hi) {
  double t0 = 0, t1 = 1;
  for (int k = 0; k < 3; ++k) {
    const double d = b[k] - a[k];
    if (d == 0) {
      if (a[k] < lo[k] || a[k] > hi[k]) return false;
      continue;
    }
    double u = (lo[k] - a[k]) / d, v = (hi[k] - a[k]) / d;
    if (u > v) std::swap(u, v);
    t0 = std::max(t0, u);
    t1 = std::min(t1, v);
    if (t0 > t1) return false;
  }
  return true;
}

/// Every voxel of g against one triangle: Open3D's IntersectionTest::TriangleAABB (Akenine-Möller's
/// tribox3) for proper triangles. For degenerate ones (c on the segment ab, or a point)
/// the exact slab test of ab instead: tribox3's plane test assumes the three vertices
/// project equally on the normal, which fails for the rounding-noise normal of a collinear triangle,
/// and then it misses voxels the segment crosses.
std::vector<std::uint32_t> brute_force(const GridGeometry& g, const Vec3& a, const Vec3& b, const Vec3& c,
                                       bool degenerate) {
  std::vector<std::uint32_t> out;
  const double h = g.resolution / 2;
  const Eigen::Vector3d half(h, h, h);
  const Eigen::Vector3d va(a[0], a[1], a[2]), vb(b[0], b[1], b[2]), vc(c[0], c[1], c[2]);
  for (int z = 0; z < g.depth; ++z)
    for (int y = 0; y < g.height; ++y)
      for (int x = 0; x < g.width; ++x) {
        const Vec3 centre{g.cell_center_x(x), g.cell_center_y(y), g.cell_center_z(z)};
        const bool hit = degenerate ? segment_box(a, b, {centre[0] - h, centre[1] - h, centre[2] - h},
                                                  {centre[0] + h, centre[1] + h, centre[2] + h})
                                    : open3d::geometry::IntersectionTest::TriangleAABB(
                                          Eigen::Vector3d(centre[0], centre[1], centre[2]), half, va, vb, vc);
        if (hit) out.push_back(g.index(x, y, z));
      }
  return out;
}

GridGeometry grid(int w, int h, int d, double res, double ox, double oy, double oz) {
  GridGeometry g;
  g.width = w;
  g.height = h;
  g.depth = d;
  g.resolution = res;
  g.origin_x = ox;
  g.origin_y = oy;
  g.origin_z = oz;
  g.dims = 3;
  return g;
}

// ----------------------------------------------------------------------------------------------------
// File writers (by hand, so the readers are tested against the formats, not against Open3D's writers).

struct Mesh {
  std::vector<Vec3> v;
  std::vector<Tri> t;
};

Mesh box_mesh(const Vec3& lo, const Vec3& hi) {
  Mesh m;
  for (int i = 0; i < 8; ++i) m.v.push_back({i & 1 ? hi[0] : lo[0], i & 2 ? hi[1] : lo[1], i & 4 ? hi[2] : lo[2]});
  // Two triangles per face: (0 1 3 2) z-, (4 5 7 6) z+, (0 1 5 4) y-, (2 3 7 6) y+, (0 2 6 4) x-, (1 3 7 5) x+.
  const int quads[6][4] = {{0, 1, 3, 2}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.t.push_back({q[0], q[1], q[2]});
    m.t.push_back({q[0], q[2], q[3]});
  }
  return m;
}

void write_ply_mesh(const std::string& path, const Mesh& m) {
  std::ostringstream s;
  s.precision(17);
  s << "ply\nformat ascii 1.0\nelement vertex " << m.v.size()
    << "\nproperty double x\nproperty double y\nproperty double z\nelement face " << m.t.size()
    << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const Vec3& p : m.v) s << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  for (const Tri& t : m.t) s << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  write_text(path, s.str());
}

void write_obj(const std::string& path, const Mesh& m) {
  std::ostringstream s;
  s.precision(17);
  s << "# box\n";
  for (const Vec3& p : m.v) s << "v " << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  for (const Tri& t : m.t) s << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
  write_text(path, s.str());
}

/// The box with one quad per face ("f a b c d"), as most OBJ exporters write it.
void write_obj_quads(const std::string& path, const Mesh& box) {
  std::ostringstream s;
  s.precision(17);
  for (const Vec3& p : box.v) s << "v " << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  for (std::size_t f = 0; f < box.t.size(); f += 2)  // triangles (q0 q1 q2) + (q0 q2 q3) of quad q
    s << "f " << box.t[f][0] + 1 << ' ' << box.t[f][1] + 1 << ' ' << box.t[f][2] + 1 << ' ' << box.t[f + 1][2] + 1
      << '\n';
  write_text(path, s.str());
}

void write_stl_ascii(const std::string& path, const Mesh& m) {
  std::ostringstream s;
  s.precision(17);
  s << "solid box\n";
  for (const Tri& t : m.t) {
    s << " facet normal 0 0 0\n  outer loop\n";
    for (int k = 0; k < 3; ++k) s << "   vertex " << m.v[t[k]][0] << ' ' << m.v[t[k]][1] << ' ' << m.v[t[k]][2] << '\n';
    s << "  endloop\n endfacet\n";
  }
  s << "endsolid box\n";
  write_text(path, s.str());
}

void write_stl_binary(const std::string& path, const Mesh& m) {
  std::string s(80, ' ');
  s.replace(0, 9, "box model");  // a binary STL header must not start with "solid"
  auto put = [&](const void* p, std::size_t n) { s.append(static_cast<const char*>(p), n); };
  const std::uint32_t n = static_cast<std::uint32_t>(m.t.size());
  put(&n, 4);
  for (const Tri& t : m.t) {
    const Vec3 nrm = cross(sub(m.v[t[1]], m.v[t[0]]), sub(m.v[t[2]], m.v[t[0]]));
    const float f[12] = {float(nrm[0]),       float(nrm[1]),       float(nrm[2]),       float(m.v[t[0]][0]),
                         float(m.v[t[0]][1]), float(m.v[t[0]][2]), float(m.v[t[1]][0]), float(m.v[t[1]][1]),
                         float(m.v[t[1]][2]), float(m.v[t[2]][0]), float(m.v[t[2]][1]), float(m.v[t[2]][2])};
    put(f, sizeof f);
    const std::uint16_t attr = 0;
    put(&attr, 2);
  }
  write_text(path, s);
}

void write_ply_points(const std::string& path, const std::vector<Vec3>& pts) {
  std::ostringstream s;
  s.precision(17);
  s << "ply\nformat ascii 1.0\nelement vertex " << pts.size()
    << "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  for (const Vec3& p : pts) s << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  write_text(path, s.str());
}

std::vector<std::uint32_t> occupied(const World& w) {
  std::vector<std::uint32_t> out;
  for (std::uint32_t i = 0; i < w.cells.size(); ++i)
    if (w.cells[i] == CellState::Occupied) out.push_back(i);
  return out;
}

bool occupied_at(const World& w, const Vec3& p) {
  int cx, cy, cz;
  if (!w.geometry.cell_of(p[0], p[1], p[2], cx, cy, cz)) return false;
  return w.at(cx, cy, cz) == CellState::Occupied;
}

SceneImportConfig config(double res, double margin, const std::string& up = "+z") {
  SceneImportConfig c;
  c.resolution = res;
  c.margin = margin;
  c.up = up;
  return c;
}

/// The InputError message of f(); fails the test if f does not throw one.
template <typename F>
std::string input_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected InputError, got std::exception: " << e.what();
    return "";
  }
  ADD_FAILURE() << "expected InputError, nothing thrown";
  return "";
}

std::string data_cache() {
  const char* env = std::getenv("EXPLORE_DATA_CACHE");
  return env && *env ? env : EXPLORE_DATA_CACHE;
}

// ----------------------------------------------------------------------------------------------------
// Voxelisation.

TEST(SceneImportVoxelise, RandomTrianglesMatchExactBruteForceSamplingAndDistance) {
  // A generic (not binary-exact) origin, so no vertex lands on a voxel boundary by construction.
  const GridGeometry g = grid(12, 10, 8, 0.25, -1.3, 0.7, 0.2);
  const double lo[3] = {g.origin_x - 0.4, g.origin_y - 0.4, g.origin_z - 0.4};
  const double hi[3] = {g.origin_x + g.extent_x() + 0.4, g.origin_y + g.extent_y() + 0.4,
                        g.origin_z + g.extent_z() + 0.4};
  explore::Rng rng(20170529);
  auto random_point = [&]() {
    return Vec3{rng.uniform(lo[0], hi[0]), rng.uniform(lo[1], hi[1]), rng.uniform(lo[2], hi[2])};
  };
  std::vector<Vec3> verts;
  std::vector<Tri> tris;
  for (int i = 0; i < 320; ++i) {
    const Vec3 a = random_point();
    Vec3 b, c;
    switch (i % 5) {
      case 0:  // small
      case 1: {
        const double s = i % 5 == 0 ? 0.1 : 0.6;
        b = {a[0] + rng.uniform(-s, s), a[1] + rng.uniform(-s, s), a[2] + rng.uniform(-s, s)};
        c = {a[0] + rng.uniform(-s, s), a[1] + rng.uniform(-s, s), a[2] + rng.uniform(-s, s)};
        break;
      }
      case 2:  // large, across the grid
        b = random_point();
        c = random_point();
        break;
      case 3: {  // sliver: c almost on ab
        b = random_point();
        const double t = rng.uniform();
        c = {a[0] + t * (b[0] - a[0]) + 1e-4, a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2]) - 1e-4};
        break;
      }
      default:  // degenerate: a segment (c on ab) or a point
        b = i % 10 == 4 ? random_point() : a;
        c = {(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2};
        break;
    }
    const int base = static_cast<int>(verts.size());
    verts.insert(verts.end(), {a, b, c});
    tris.push_back({base, base + 1, base + 2});
  }

  const double half_diagonal = std::sqrt(3.0) / 2 * g.resolution;
  std::set<std::uint32_t> all;
  std::size_t total = 0, mismatched = 0;
  for (std::size_t t = 0; t < tris.size(); ++t) {
    const Vec3 &a = verts[tris[t][0]], &b = verts[tris[t][1]], &c = verts[tris[t][2]];
    const std::vector<std::uint32_t> got = explore::voxelise_triangles(g, verts, {tris[t]});
    ASSERT_TRUE(std::is_sorted(got.begin(), got.end()));
    // (1) exact: the same set as an independent exact test over every voxel of the grid.
    const bool degenerate = t % 5 == 4;  // c is the midpoint of ab (up to rounding), or a = b = c
    const std::vector<std::uint32_t> expected = brute_force(g, a, b, c, degenerate);
    if (got != expected) {
      ++mismatched;
      ADD_FAILURE() << "triangle " << t << ": " << got.size() << " voxels, brute force " << expected.size();
    }
    // (2) coverage: every sampled point of the triangle lies in a voxel of the result.
    for (int s = 0; s < 1500; ++s) {
      double u = rng.uniform(), v = rng.uniform();
      if (s < 3) u = s == 1, v = s == 2;  // the vertices
      if (u + v > 1) u = 1 - u, v = 1 - v;
      const Vec3 p{a[0] + u * (b[0] - a[0]) + v * (c[0] - a[0]), a[1] + u * (b[1] - a[1]) + v * (c[1] - a[1]),
                   a[2] + u * (b[2] - a[2]) + v * (c[2] - a[2])};
      int cx, cy, cz;
      if (!g.cell_of(p[0], p[1], p[2], cx, cy, cz)) continue;
      ASSERT_TRUE(std::binary_search(got.begin(), got.end(), g.index(cx, cy, cz)))
          << "triangle " << t << " sample " << s << " lies in voxel (" << cx << ", " << cy << ", " << cz
          << ") which the voxelisation misses";
    }
    // (3) tightness: every voxel of the result is within half a voxel diagonal of the triangle.
    for (std::uint32_t i : got) {
      int cx, cy, cz;
      g.coords(i, cx, cy, cz);
      const Vec3 centre{g.cell_center_x(cx), g.cell_center_y(cy), g.cell_center_z(cz)};
      ASSERT_LE(point_triangle_distance(centre, a, b, c), half_diagonal + 1e-9) << "triangle " << t << " voxel " << i;
    }
    all.insert(got.begin(), got.end());
    total += got.size();
  }
  EXPECT_EQ(mismatched, 0u);
  EXPECT_GT(total, 2000u) << "the random triangles should touch many voxels";
  // All triangles at once: the union, ascending.
  const std::vector<std::uint32_t> together = explore::voxelise_triangles(g, verts, tris);
  EXPECT_EQ(together, std::vector<std::uint32_t>(all.begin(), all.end()));
}

TEST(SceneImportVoxelise, ClosedBoxesOnBoundariesCornersAndClipping) {
  // Binary-exact grid: 0.25 m voxels from the origin, so the coordinates below are exact.
  const GridGeometry g = grid(8, 8, 8, 0.25, 0.0, 0.0, 0.0);
  auto voxels = [&](const std::vector<Vec3>& v, const std::vector<Tri>& t) {
    return explore::voxelise_triangles(g, v, t);
  };
  // A rectangle in the plane z = 0.5, the boundary between layers 1 and 2: closed boxes touch both.
  const std::vector<Vec3> rect = {{0.3, 0.3, 0.5}, {1.2, 0.3, 0.5}, {1.2, 1.2, 0.5}, {0.3, 1.2, 0.5}};
  const auto in_plane = voxels(rect, {{0, 1, 2}, {0, 2, 3}});
  std::vector<std::uint32_t> expected;
  for (int z = 1; z <= 2; ++z)
    for (int y = 1; y <= 4; ++y)
      for (int x = 1; x <= 4; ++x) expected.push_back(g.index(x, y, z));
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(in_plane, expected);
  // Inside one voxel: exactly that voxel.
  EXPECT_EQ(voxels({{0.3, 0.3, 0.3}, {0.4, 0.3, 0.3}, {0.3, 0.4, 0.45}}, {{0, 1, 2}}),
            std::vector<std::uint32_t>{g.index(1, 1, 1)});
  // Touching a voxel corner with one vertex: all 8 voxels sharing the corner.
  EXPECT_EQ(voxels({{0.5, 0.5, 0.5}, {0.6, 0.55, 0.6}, {0.55, 0.7, 0.7}}, {{0, 1, 2}}).size(), 8u);
  // Entirely outside the grid: nothing. Partly outside: clipped to the grid.
  EXPECT_TRUE(voxels({{-1, -1, -1}, {-0.5, -1, -1}, {-1, -0.5, -1}}, {{0, 1, 2}}).empty());
  const auto clipped = voxels({{-5, 0.1, 0.1}, {5, 0.1, 0.1}, {-5, 0.2, 0.2}}, {{0, 1, 2}});
  EXPECT_EQ(clipped.size(), 8u);  // the row x = 0..7 of voxel (·, 0, 0)
  // Non-finite vertices are ignored; a bad index is an error.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(voxels({{nan, 0.1, 0.1}, {0.2, 0.1, 0.1}, {0.1, 0.2, 0.1}}, {{0, 1, 2}}).empty());
  EXPECT_THROW(voxels({{0, 0, 0}}, {{0, 0, 3}}), InputError);
  EXPECT_THROW(voxels({{0, 0, 0}}, {{-1, 0, 0}}), InputError);
}

// ----------------------------------------------------------------------------------------------------
// Meshes.

TEST(SceneImportMesh, BoxFromPlyObjStlIsTheExactShell) {
  TempDir dir("scene_mesh");
  const Vec3 lo{0.1, -0.2, 0.3}, hi{1.1, 0.4, 0.7};
  const Mesh box = box_mesh(lo, hi);
  write_ply_mesh(dir.file("box.ply"), box);
  write_obj(dir.file("box.obj"), box);
  write_stl_binary(dir.file("box.stl"), box);
  write_obj_quads(dir.file("quads.obj"), box);
  write_stl_ascii(dir.file("ascii.stl"), box);
  const SceneImportConfig cfg = config(0.1, 0.5);
  std::vector<std::uint32_t> first;
  for (const char* name : {"box.ply", "box.obj", "box.stl", "ascii.stl", "quads.obj"}) {
    SCOPED_TRACE(name);
    SceneInfo info;
    const World w = explore::load_scene(dir.file(name), cfg, info);
    const GridGeometry& g = w.geometry;
    EXPECT_EQ(w.source, dir.file(name));
    EXPECT_EQ(info.kind, "mesh");
    EXPECT_EQ(info.elements, 12u) << "quads are triangulated";
    EXPECT_EQ(g.dims, 3);
    // 1.0 x 0.6 x 0.4 m: 11 x 7 x 5 voxels (extreme faces on voxel centres), 5 voxels of margin on
    // every side but below, where there is one free layer.
    EXPECT_EQ(g.width, 11 + 10);
    EXPECT_EQ(g.height, 7 + 10);
    EXPECT_EQ(g.depth, 1 + 5 + 5);
    EXPECT_NEAR(g.origin_x, lo[0] - 5.5 * 0.1, 1e-6);
    EXPECT_NEAR(g.origin_y, lo[1] - 5.5 * 0.1, 1e-6);
    EXPECT_NEAR(g.origin_z, lo[2] - 1.5 * 0.1, 1e-6);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(info.min[k], lo[k], 1e-6);
      EXPECT_NEAR(info.max[k], hi[k], 1e-6);
    }
    // The shell of an 11 x 7 x 5 block: 385 − 9·5·3 = 250 voxels, hollow inside.
    EXPECT_EQ(info.occupied, 250u);
    const auto occ = occupied(w);
    EXPECT_EQ(occ.size(), 250u);
    for (std::uint32_t i : occ) {
      int cx, cy, cz;
      g.coords(i, cx, cy, cz);
      EXPECT_TRUE(cx >= 5 && cx <= 15 && cy >= 5 && cy <= 11 && cz >= 1 && cz <= 5) << cx << " " << cy << " " << cz;
      EXPECT_TRUE(cx == 5 || cx == 15 || cy == 5 || cy == 11 || cz == 1 || cz == 5) << "interior voxel set";
    }
    EXPECT_EQ(w.at(10, 8, 3), CellState::Free);
    EXPECT_EQ(w.count(CellState::Outside), 0u);
    if (first.empty())
      first = occ;
    else
      EXPECT_EQ(occ, first) << "all formats give the same voxels";
  }
}

TEST(SceneImportScale, AFileInMillimetresGivesTheWorldOfTheSameFileInMetres) {
  // The box of BoxFromPlyObjStlIsTheExactShell and a cloud, written in metres and in millimetres.
  TempDir dir("scene_scale");
  const Vec3 lo{0.1, -0.2, 0.3}, hi{1.1, 0.4, 0.7};
  const Mesh box = box_mesh(lo, hi);
  Mesh box_mm = box;
  for (auto& v : box_mm.v)
    for (double& c : v) c *= 1000;
  write_stl_binary(dir.file("m.stl"), box);
  write_stl_binary(dir.file("mm.stl"), box_mm);
  std::vector<Vec3> cloud, cloud_cm;
  for (int i = 0; i < 40; ++i) cloud.push_back({0.013 * i, 0.31 + 0.007 * (i % 5), 0.05 * (i % 7)});
  for (const Vec3& p : cloud) cloud_cm.push_back({p[0] * 100, p[1] * 100, p[2] * 100});
  write_ply_points(dir.file("m.ply"), cloud);
  write_ply_points(dir.file("cm.ply"), cloud_cm);
  for (const auto& [metres, scaled, unit] :
       {std::tuple<const char*, const char*, const char*>{"m.stl", "mm.stl", "mm"}, {"m.ply", "cm.ply", "cm"}}) {
    SCOPED_TRACE(scaled);
    SceneImportConfig cfg = config(0.1, 0.5);
    const World a = explore::load_scene(dir.file(metres), cfg);
    cfg.scale = explore::parse_scene_scale(unit, "world.scale");
    const World b = explore::load_scene(dir.file(scaled), cfg);
    EXPECT_EQ(a.cells, b.cells);
    EXPECT_EQ(a.geometry.width, b.geometry.width);
    EXPECT_EQ(a.geometry.height, b.geometry.height);
    EXPECT_EQ(a.geometry.depth, b.geometry.depth);
    // Binary STL stores float32: 0.1 in metres is 0.1 + 1.5e-9, while 100 mm is exact.
    EXPECT_NEAR(a.geometry.origin_x, b.geometry.origin_x, 1e-6);
    EXPECT_NEAR(a.geometry.origin_z, b.geometry.origin_z, 1e-6);
  }
  // Without the scale, the millimetre box is a grid of about 10^10 voxels: refused, not allocated.
  EXPECT_NE(input_error([&] { explore::load_scene(dir.file("mm.stl"), config(0.1, 0.5)); }).find("voxels"),
            std::string::npos);
  EXPECT_EQ(explore::parse_scene_scale("m", "f"), 1.0);
  EXPECT_EQ(explore::parse_scene_scale("0.0254", "f"), 0.0254);  // inches
  for (const char* bad : {"km", "0", "-1", "1e400", "2 m", ""})
    EXPECT_EQ(
        input_error([&] { explore::parse_scene_scale(bad, "world.scale"); }).rfind("world.scale must be mm, cm, m", 0),
        0u)
        << bad;
}

TEST(SceneImportMesh, UpAxisRotatesTheFileUpToPlusZ) {
  // The named rotations map their axis to +z and are proper rotations.
  const std::pair<const char*, Vec3> axes[] = {{"+x", {1, 0, 0}},  {"-x", {-1, 0, 0}}, {"+y", {0, 1, 0}},
                                               {"-y", {0, -1, 0}}, {"+z", {0, 0, 1}},  {"-z", {0, 0, -1}}};
  for (const auto& [name, axis] : axes) {
    SCOPED_TRACE(name);
    EXPECT_EQ(explore::rotate_up(name, axis), (Vec3{0, 0, 1}));
    const Vec3 ex = explore::rotate_up(name, {1, 0, 0}), ey = explore::rotate_up(name, {0, 1, 0}),
               ez = explore::rotate_up(name, {0, 0, 1});
    EXPECT_EQ(cross(ex, ey), ez) << "det +1";
  }
  EXPECT_EQ(explore::rotate_up("+y", {1, 2, 3}), (Vec3{1, -3, 2}));
  EXPECT_EQ(explore::rotate_up("-x", {1, 2, 3}), (Vec3{3, 2, -1}));
  // A direction: the minimal rotation, agreeing with the named axis it equals.
  const Vec3 r = explore::rotate_up("0 2 0", {1, 2, 3});
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(r[k], (Vec3{1, -3, 2})[k], 1e-12);
  const double s = std::sqrt(0.5);
  const Vec3 t = explore::rotate_up("0, 1, 1", {0, s, s});
  EXPECT_NEAR(t[2], 1.0, 1e-12);
  EXPECT_THROW(explore::rotate_up("auto", {0, 0, 1}), InputError);
  EXPECT_THROW(explore::rotate_up("up", {0, 0, 1}), InputError);

  // A 1.0 x 0.6 x 0.4 box (file frame) loaded with each up axis: its extents permute accordingly.
  TempDir dir("scene_up");
  write_ply_mesh(dir.file("box.ply"), box_mesh({0, 0, 0}, {1.0, 0.6, 0.4}));
  const std::pair<const char*, Vec3> extents[] = {{"+z", {1.0, 0.6, 0.4}}, {"-z", {1.0, 0.6, 0.4}},
                                                  {"+y", {1.0, 0.4, 0.6}}, {"-y", {1.0, 0.4, 0.6}},
                                                  {"+x", {0.4, 0.6, 1.0}}, {"-x", {0.4, 0.6, 1.0}}};
  for (const auto& [name, extent] : extents) {
    SCOPED_TRACE(name);
    SceneInfo info;
    const World w = explore::load_scene(dir.file("box.ply"), config(0.1, 0.3, name), info);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(info.max[k] - info.min[k], extent[k], 1e-9);
    EXPECT_EQ(w.geometry.depth, 1 + static_cast<int>(std::lround(extent[2] / 0.1)) + 1 + 3);
  }

  // A marker point along the file's up axis ends on top, whatever that axis is.
  for (const auto& [name, axis] : axes) {
    SCOPED_TRACE(name);
    const Vec3 perpendicular = axis[0] != 0 ? Vec3{0, 0.5, 0} : Vec3{0.5, 0, 0};
    write_ply_points(dir.file("marker.ply"), {{0, 0, 0}, perpendicular, {axis[0], axis[1], axis[2]}});
    SceneInfo info;
    const World w = explore::load_scene(dir.file("marker.ply"), config(0.1, 0.2, name), info);
    EXPECT_NEAR(info.max[2] - info.min[2], 1.0, 1e-6);
    EXPECT_EQ(info.up, axis);
    EXPECT_TRUE(occupied_at(w, {0, 0, 1.0})) << "the marker is above the origin";
    EXPECT_TRUE(occupied_at(w, {0, 0, 0}));
  }
}

// ----------------------------------------------------------------------------------------------------
// Point clouds.

TEST(SceneImportPoints, PlyAndPcdCloudsGiveEachPointsVoxel) {
  TempDir dir("scene_points");
  // Five points 0.3 m apart (distinct voxels at 0.1 m) and one more in the first point's voxel.
  const std::vector<Vec3> pts = {{0, 0, 0}, {0.3, 0, 0}, {0, 0.3, 0}, {0, 0, 0.3}, {0.3, 0.3, 0.3}, {0.02, 0.01, 0.03}};
  write_ply_points(dir.file("cloud.ply"), pts);
  const SceneImportConfig cfg = config(0.1, 0.4);
  SceneInfo info;
  const World ply = explore::load_scene(dir.file("cloud.ply"), cfg, info);
  EXPECT_EQ(info.kind, "points");
  EXPECT_EQ(info.elements, 6u);
  EXPECT_EQ(info.occupied, 5u);
  for (const Vec3& p : pts) EXPECT_TRUE(occupied_at(ply, p));
  EXPECT_EQ(ply.geometry.width, 4 + 8);  // 0..0.3 m: 4 voxels, plus 4 voxels of margin each side
  EXPECT_EQ(ply.geometry.depth, 1 + 4 + 4);

  // An organised ASCII PCD (3 x 3) with NaN pixels: they are dropped and counted.
  std::ostringstream pcd;
  pcd << "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nHEIGHT 3\n"
         "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 9\nDATA ascii\n";
  for (const Vec3& p : pts) pcd << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  pcd << "nan nan nan\nnan nan nan\nnan nan nan\n";
  write_text(dir.file("organised.pcd"), pcd.str());
  SceneInfo pinfo;
  const World ascii = explore::load_scene(dir.file("organised.pcd"), cfg, pinfo);
  EXPECT_EQ(pinfo.elements, 6u);
  EXPECT_EQ(pinfo.dropped, 3u);
  EXPECT_EQ(occupied(ascii), occupied(ply));

  // binary_compressed PCD (the format of the PCL scans), written by Open3D.
  open3d::geometry::PointCloud cloud;
  for (const Vec3& p : pts) cloud.points_.emplace_back(p[0], p[1], p[2]);
  open3d::io::WritePointCloudOption opt(open3d::io::WritePointCloudOption::IsAscii::Binary,
                                        open3d::io::WritePointCloudOption::Compressed::Compressed);
  ASSERT_TRUE(open3d::io::WritePointCloud(dir.file("compressed.pcd"), cloud, opt));
  ASSERT_NE(explore_test::read_text(dir.file("compressed.pcd")).find("DATA binary_compressed"), std::string::npos);
  const World compressed = explore::load_scene(dir.file("compressed.pcd"), cfg);
  EXPECT_EQ(occupied(compressed), occupied(ply));
}

TEST(SceneImportPoints, AutoUpLevelsTheDominantPlane) {
  // A 1.2 x 1.0 m "table" tilted 25° about x, with a block of "objects" on it and a little noise.
  TempDir dir("scene_auto");
  const double tilt = 25.0 * M_PI / 180.0;
  const Vec3 normal{0, -std::sin(tilt), std::cos(tilt)};  // the table's up in the file frame
  const Vec3 along{0, std::cos(tilt), std::sin(tilt)};    // in-plane, perpendicular to x
  explore::Rng rng(7);
  std::vector<Vec3> pts;
  auto at = [&](double x, double v, double h) {
    return Vec3{x, along[1] * v + normal[1] * h, along[2] * v + normal[2] * h + 1.0};
  };
  for (int i = 0; i < 20000; ++i)
    pts.push_back(at(rng.uniform(-0.6, 0.6), rng.uniform(-0.5, 0.5), rng.uniform(-0.002, 0.002)));
  for (int i = 0; i < 3000; ++i)
    pts.push_back(at(rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), rng.uniform(0.02, 0.3)));
  write_ply_points(dir.file("tilted.ply"), pts);
  SceneInfo info;
  const World w = explore::load_scene(dir.file("tilted.ply"), config(0.02, 0.5, "auto"), info);
  EXPECT_GT(dot(info.up, normal), 0.9999) << info.up[0] << " " << info.up[1] << " " << info.up[2];
  EXPECT_GT(info.plane_fraction, 0.8);
  EXPECT_LT(info.plane_fraction, 0.9);
  // Levelled: the table spans at most two voxel layers, the objects stand on top of it.
  std::vector<std::size_t> per_layer(w.geometry.depth, 0);
  for (std::uint32_t i : occupied(w)) {
    int cx, cy, cz;
    w.geometry.coords(i, cx, cy, cz);
    ++per_layer[cz];
  }
  EXPECT_EQ(per_layer[0], 0u);
  EXPECT_GT(per_layer[1] + per_layer[2], 2500u) << "60 x 50 table voxels in the lowest layers";
  EXPECT_LT(per_layer[3], 200u) << "nothing but the objects above the table";
  EXPECT_NEAR(info.max[2] - info.min[2], 0.3, 0.02);
  // The same direction given explicitly gives the same world.
  std::ostringstream explicit_up;
  explicit_up.precision(17);
  explicit_up << info.up[0] << ' ' << info.up[1] << ' ' << info.up[2];
  const World same = explore::load_scene(dir.file("tilted.ply"), config(0.02, 0.5, explicit_up.str()));
  EXPECT_EQ(occupied(same), occupied(w));
}

// ----------------------------------------------------------------------------------------------------
// OctoMap.

TEST(SceneImportOctomap, BinaryAndFullTreesRoundTrip) {
  TempDir dir("scene_octomap");
  const double r = 0.05;
  octomap::OcTree tree(r);
  // 10 single occupied voxels, 5 free ones, and 8 sibling voxels that prune into one 0.1 m leaf.
  std::vector<Vec3> occupied_points, free_points;
  for (int i = 0; i < 10; ++i)
    occupied_points.push_back({0.025 + 0.1 * i, 0.125 + 0.05 * (i % 3), 0.275 + 0.1 * (i % 4)});
  for (int i = 0; i < 5; ++i) free_points.push_back({0.075 + 0.1 * i, 0.675, 0.025});
  for (const Vec3& p : occupied_points) tree.updateNode(octomap::point3d(p[0], p[1], p[2]), true);
  for (const Vec3& p : free_points) tree.updateNode(octomap::point3d(p[0], p[1], p[2]), false);
  std::vector<Vec3> block;
  for (int k = 0; k < 8; ++k) block.push_back({k & 1 ? 0.475 : 0.425, k & 2 ? 0.475 : 0.425, k & 4 ? 0.475 : 0.425});
  for (const Vec3& p : block) tree.updateNode(octomap::point3d(p[0], p[1], p[2]), true);
  tree.updateInnerOccupancy();
  tree.prune();
  std::size_t big_leaves = 0;
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) big_leaves += it.getSize() > 1.5 * r;
  ASSERT_EQ(big_leaves, 1u) << "the 8-voxel block is one pruned leaf";
  ASSERT_TRUE(tree.writeBinary(dir.file("tree.bt")));
  ASSERT_TRUE(tree.write(dir.file("tree.ot")));

  for (const char* name : {"tree.bt", "tree.ot"}) {
    SCOPED_TRACE(name);
    SceneInfo info;
    const World w = explore::load_scene(dir.file(name), config(r, 0.2), info);
    EXPECT_EQ(info.kind, "octree");
    EXPECT_EQ(info.elements, 11u);  // occupied leaves
    EXPECT_EQ(info.occupied, 18u);
    for (const Vec3& p : occupied_points) EXPECT_TRUE(occupied_at(w, p));
    for (const Vec3& p : block) EXPECT_TRUE(occupied_at(w, p));
    for (const Vec3& p : free_points) EXPECT_FALSE(occupied_at(w, p));
    // Voxels coincide with the tree's cells: the lowest occupied cell [0.25, 0.3) is layer 1.
    EXPECT_NEAR(w.geometry.origin_z, 0.25 - r, 1e-6);  // OctoMap coordinates are floats
    EXPECT_NEAR(info.min[0], 0.0, 1e-6);
    EXPECT_NEAR(info.max[0], 0.95, 1e-6);
  }
  // Finer voxels: each 0.05 m cell holds 8 voxel centres.
  EXPECT_EQ(explore::load_scene(dir.file("tree.bt"), config(r / 2, 0.2)).count(CellState::Occupied), 18u * 8u);
  // Rotated: the same cells, reoriented.
  SceneInfo rot;
  const World wx = explore::load_scene(dir.file("tree.bt"), config(r, 0.2, "+x"), rot);
  EXPECT_EQ(rot.occupied, 18u);
  for (const Vec3& p : occupied_points) EXPECT_TRUE(occupied_at(wx, explore::rotate_up("+x", p)));
  // An oblique up: leaves become rotated cubes; the voxel count follows their volume.
  const std::size_t oblique =
      explore::load_scene(dir.file("tree.bt"), config(r / 4, 0.2, "0 1 1")).count(CellState::Occupied);
  EXPECT_NEAR(static_cast<double>(oblique), 18.0 * 64.0, 0.2 * 18 * 64);
}

// ----------------------------------------------------------------------------------------------------
// Bad input.

TEST(SceneImportErrors, BadFilesNameTheFileInOneLine) {
  TempDir dir("scene_errors");
  const SceneImportConfig cfg = config(0.05, 0.5);
  auto expect_error = [&](const std::string& path, const std::string& fragment) {
    SCOPED_TRACE(path);
    const std::string msg = input_error([&] { explore::load_scene(path, cfg); });
    EXPECT_EQ(msg.rfind(path + ": ", 0), 0u) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    EXPECT_NE(msg.find(fragment), std::string::npos) << msg;
  };
  expect_error(dir.file("missing.ply"), "not found");
  write_text(dir.file("scene.xyz"), "0 0 0\n");
  expect_error(dir.file("scene.xyz"), "unknown scene format '.xyz'");
  expect_error(dir.path().string(), "directory");
  for (const char* ext : {".ply", ".pcd", ".obj", ".stl", ".bt", ".ot"}) {
    const std::string empty = dir.file(std::string("empty") + ext), junk = dir.file(std::string("junk") + ext);
    write_text(empty, "");
    expect_error(empty, "empty file");
    std::string bytes;
    explore::Rng rng(3);
    for (int i = 0; i < 4000; ++i) bytes.push_back(static_cast<char>(rng.index(256)));
    write_text(junk, bytes);
    expect_error(junk, "");
  }
  // Well-formed but empty geometry, and broken structure.
  write_text(dir.file("points_only.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
  expect_error(dir.file("points_only.obj"), "no triangles");
  write_text(dir.file("no_end.ply"), "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n");
  expect_error(dir.file("no_end.ply"), "end_header");
  write_text(dir.file("bad_index.ply"),
             "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
             "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
  expect_error(dir.file("bad_index.ply"), "");
  write_text(dir.file("no_points.pcd"),
             "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n"
             "nan nan nan\nnan nan nan\n");
  expect_error(dir.file("no_points.pcd"), "");
  // A truncated OctoMap file: header intact, data cut short.
  octomap::OcTree tree(0.1);
  for (int i = 0; i < 200; ++i)
    tree.updateNode(octomap::point3d(0.1 * (i % 10), 0.1 * (i / 10 % 10), 0.1 * (i / 100)), true);
  ASSERT_TRUE(tree.writeBinary(dir.file("full.bt")));
  const std::string full = explore_test::read_text(dir.file("full.bt"));
  write_text(dir.file("truncated.bt"), full.substr(0, full.size() - 40));
  expect_error(dir.file("truncated.bt"), "");
  // An octree with only free space.
  octomap::OcTree free_tree(0.1);
  free_tree.updateNode(octomap::point3d(0.05f, 0.05f, 0.05f), false);
  ASSERT_TRUE(free_tree.writeBinary(dir.file("free.bt")));
  expect_error(dir.file("free.bt"), "no occupied");
}

TEST(SceneImportErrors, HugeGridsAreRefusedAndConfigIsValidated) {
  TempDir dir("scene_limits");
  write_ply_mesh(dir.file("box.ply"), box_mesh({0, 0, 0}, {10, 10, 3}));
  const auto start = std::chrono::steady_clock::now();
  const std::string msg = input_error([&] { explore::load_scene(dir.file("box.ply"), config(0.001, 2.0)); });
  EXPECT_NE(msg.find("max_voxels"), std::string::npos) << msg;
  EXPECT_EQ(msg.rfind(dir.file("box.ply") + ": ", 0), 0u) << msg;
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 2.0)
      << "refused, not allocated";
  SceneImportConfig small = config(0.1, 0.0);
  small.max_voxels = 100;
  EXPECT_NE(input_error([&] { explore::load_scene(dir.file("box.ply"), small); }).find("max_voxels"),
            std::string::npos);

  auto field_error = [](SceneImportConfig c) { return input_error([&] { explore::validate(c, "world."); }); };
  SceneImportConfig c;
  EXPECT_NO_THROW(explore::validate(c, "world."));
  c.resolution = 0;
  EXPECT_EQ(field_error(c).rfind("world.resolution: ", 0), 0u);
  c.resolution = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(field_error(c).rfind("world.resolution: ", 0), 0u);
  c.resolution = std::numeric_limits<double>::infinity();
  EXPECT_EQ(field_error(c).rfind("world.resolution: ", 0), 0u);
  c = SceneImportConfig{};
  for (const char* bad : {"z", "up", "+w", "", "0 0 0", "1 2", "1 2 3 4", "nan 0 1"}) {
    c.up = bad;
    EXPECT_EQ(field_error(c).rfind("world.up: ", 0), 0u) << bad;
  }
  for (const char* good : {"+x", "-x", "+y", "-y", "+z", "-z", "auto", "0 0.87 0.48", "0,1,0"}) {
    c.up = good;
    EXPECT_NO_THROW(explore::validate(c, "world.")) << good;
  }
  c = SceneImportConfig{};
  c.margin = -0.1;
  EXPECT_EQ(field_error(c).rfind("world.margin: ", 0), 0u);
  c.margin = std::numeric_limits<double>::infinity();
  EXPECT_EQ(field_error(c).rfind("world.margin: ", 0), 0u);
  // load_scene validates too.
  EXPECT_EQ(input_error([&] { explore::load_scene(dir.file("box.ply"), config(-1, 0)); }).rfind("world.resolution", 0),
            0u);
}

// ----------------------------------------------------------------------------------------------------
// The real PCL scans (scripts/fetch-test-data.sh).

std::string scan(const std::string& name) { return data_cache() + "/pcl/" + name; }

#define REQUIRE_SCAN(path)            \
  if (!std::filesystem::exists(path)) \
  GTEST_SKIP() << path << " is missing: run scripts/fetch-test-data.sh (downloads Debian's python3-pcl)"

TEST(SceneImportReal, TableSceneLms400BinaryCompressed) {
  const std::string path = scan("table_scene_lms400.pcd");
  REQUIRE_SCAN(path);
  for (const char* up : {"+y", "auto"}) {
    SCOPED_TRACE(up);
    SceneInfo info;
    const auto start = std::chrono::steady_clock::now();
    const World w = explore::load_scene(path, config(0.02, 2.0, up), info);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const GridGeometry& g = w.geometry;
    std::printf(
        "[ info     ] %s up %s: %zu points, %zu occupied voxels of %d x %d x %d, bbox %.2f x %.2f x %.2f m, "
        "up (%.3f %.3f %.3f), plane %.0f%%, %.2f s\n",
        path.c_str(), up, info.elements, info.occupied, g.width, g.height, g.depth, info.max[0] - info.min[0],
        info.max[1] - info.min[1], info.max[2] - info.min[2], info.up[0], info.up[1], info.up[2],
        100 * info.plane_fraction, seconds);
    EXPECT_EQ(info.elements + info.dropped, 460400u);
    EXPECT_GT(info.elements, 450000u);
    EXPECT_GT(info.occupied, 5000u) << "floor and table top at 2 cm: about 10^4 voxels";
    EXPECT_LT(info.occupied, 50000u);
    for (int k = 0; k < 3; ++k) {
      EXPECT_GT(info.max[k] - info.min[k], 0.5) << "axis " << k;
      EXPECT_LT(info.max[k] - info.min[k], 3.0) << "axis " << k;
    }
    EXPECT_EQ(w.count(CellState::Occupied), info.occupied);
    EXPECT_LE(g.size(), SceneImportConfig{}.max_voxels);
    if (std::string(up) == "auto") {
      // The floor (≈60 % of the points) levelled: the scan's up is ≈ 29° from +y towards +z.
      EXPECT_GT(dot(info.up, {0.007, 0.876, 0.483}), 0.995);
      EXPECT_GT(info.plane_fraction, 0.5);
      EXPECT_NEAR(info.max[2] - info.min[2], 0.8, 0.2) << "floor to the top of the objects on the table";
    }
  }
}

TEST(SceneImportReal, OrganisedKinectCloudDropsNaNs) {
  const std::string path = scan("milk_cartoon_all_small_clorox.pcd");
  REQUIRE_SCAN(path);
  SceneInfo info;
  const auto start = std::chrono::steady_clock::now();
  const World w = explore::load_scene(path, config(0.02, 2.0, "auto"), info);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "[ info     ] %s up auto: %zu points (%zu NaN dropped), %zu occupied voxels, bbox %.2f x %.2f x %.2f m, "
      "up (%.3f %.3f %.3f), plane %.0f%%, %.2f s\n",
      path.c_str(), info.elements, info.dropped, info.occupied, info.max[0] - info.min[0], info.max[1] - info.min[1],
      info.max[2] - info.min[2], info.up[0], info.up[1], info.up[2], 100 * info.plane_fraction, seconds);
  EXPECT_EQ(info.elements + info.dropped, 640u * 480u);
  EXPECT_GT(info.dropped, 10000u) << "an organised Kinect cloud has pixels without depth";
  EXPECT_GT(info.occupied, 3000u) << "table top and objects at 2 cm";
  EXPECT_GT(dot(info.up, {0.006, 0.821, 0.571}), 0.995) << "the table's normal";
  EXPECT_LT(info.max[2] - info.min[2], 0.6) << "levelled: only the objects rise above the table";
  EXPECT_EQ(w.count(CellState::Occupied), info.occupied);
}

}  // namespace
