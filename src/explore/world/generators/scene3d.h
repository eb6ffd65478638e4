#pragma once
// The toolkit of the 3D generators: small linear algebra, primitives (oriented boxes, cylinders/frusta,
// ellipsoids) rasterised by testing voxel centres, scene placement and a 2D footprint mask. Parts thinner
// than a voxel are widened to one voxel, so no part of an object ever vanishes.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "explore/error.h"
#include "explore/geometry.h"
#include "explore/core/rng.h"
#include "explore/grid.h"

namespace explore::scene3d {

inline double deg(double d) { return d * kPi / 180.0; }

// ---------------------------------------------------------------------------------------------------
// Small linear algebra: points, rotations, rigid poses.

struct V3 {
  double x = 0, y = 0, z = 0;
};
inline V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V3 operator*(double s, V3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V3 cross(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline double norm(V3 a) { return std::sqrt(dot(a, a)); }
inline V3 normalized(V3 a) {
  const double n = norm(a);
  return n > 0 ? (1.0 / n) * a : V3{0, 0, 1};
}

/// Rotation matrix; column j is the local axis j expressed in the parent frame.
struct Mat3 {
  double m[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  V3 col(int j) const { return {m[0][j], m[1][j], m[2][j]}; }
};
inline V3 operator*(const Mat3& r, V3 v) {
  return {r.m[0][0] * v.x + r.m[0][1] * v.y + r.m[0][2] * v.z, r.m[1][0] * v.x + r.m[1][1] * v.y + r.m[1][2] * v.z,
          r.m[2][0] * v.x + r.m[2][1] * v.y + r.m[2][2] * v.z};
}
inline Mat3 operator*(const Mat3& a, const Mat3& b) {
  Mat3 c;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) c.m[i][j] = a.m[i][0] * b.m[0][j] + a.m[i][1] * b.m[1][j] + a.m[i][2] * b.m[2][j];
  return c;
}
/// R^T v: a parent-frame vector in local coordinates.
inline V3 transpose_mul(const Mat3& r, V3 v) {
  return {r.m[0][0] * v.x + r.m[1][0] * v.y + r.m[2][0] * v.z, r.m[0][1] * v.x + r.m[1][1] * v.y + r.m[2][1] * v.z,
          r.m[0][2] * v.x + r.m[1][2] * v.y + r.m[2][2] * v.z};
}
inline Mat3 from_axes(V3 x, V3 y, V3 z) {
  Mat3 r;
  const V3 c[3] = {x, y, z};
  for (int j = 0; j < 3; ++j) {
    r.m[0][j] = c[j].x;
    r.m[1][j] = c[j].y;
    r.m[2][j] = c[j].z;
  }
  return r;
}
inline Mat3 rot_x(double a) {
  const double c = std::cos(a), s = std::sin(a);
  return from_axes({1, 0, 0}, {0, c, s}, {0, -s, c});
}
inline Mat3 rot_y(double a) {
  const double c = std::cos(a), s = std::sin(a);
  return from_axes({c, 0, -s}, {0, 1, 0}, {s, 0, c});
}
inline Mat3 rot_z(double a) {
  const double c = std::cos(a), s = std::sin(a);
  return from_axes({c, s, 0}, {-s, c, 0}, {0, 0, 1});
}
/// A rotation whose local z axis is `dir` (any roll).
inline Mat3 z_along(V3 dir) {
  const V3 z = normalized(dir);
  const V3 ref = std::fabs(z.z) < 0.9 ? V3{0, 0, 1} : V3{1, 0, 0};
  const V3 x = normalized(cross(ref, z));
  return from_axes(x, cross(z, x), z);
}

/// A rigid transform T_parent_local (rotation r, translation t) placing a part in its parent's frame;
/// not a sensing pose (explore::Pose).
struct Frame {
  Mat3 r;
  V3 t;
  V3 apply(V3 p) const { return r * p + t; }
  Frame operator*(const Frame& local) const { return {r * local.r, r * local.t + t}; }
};
inline Frame at(double x, double y, double z) { return {Mat3{}, {x, y, z}}; }
inline Frame at(V3 t, const Mat3& r = Mat3{}) { return {r, t}; }

// ---------------------------------------------------------------------------------------------------
// Primitives and their rasterisation.

enum class Shape { Box, Cylinder, Ellipsoid };

/// One solid part in its local frame. Box: half extents `half`. Cylinder: axis local z, half length
/// half.z, radius half.x at z = −half.z and r_top at z = +half.z (a frustum), hollow inside `inner` (0:
/// solid). Ellipsoid: radii `half`.
struct Prim {
  Shape shape = Shape::Box;
  Frame pose;
  V3 half;
  double r_top = 0, inner = 0;
};

struct Box3 {
  V3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  void add(V3 p) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  void add(const Box3& b) {
    if (b.lo.x <= b.hi.x) add(b.lo), add(b.hi);
  }
  bool empty() const { return lo.x > hi.x; }
};

inline V3 local_half_extent(const Prim& p) {
  if (p.shape == Shape::Cylinder) {
    const double r = std::max(p.half.x, p.r_top);
    return {r, r, p.half.z};
  }
  return p.half;
}

inline Box3 bounds(const Prim& p) {
  const V3 h = local_half_extent(p);
  Box3 b;
  for (int i = 0; i < 8; ++i) b.add(p.pose.apply({(i & 1) ? h.x : -h.x, (i & 2) ? h.y : -h.y, (i & 4) ? h.z : -h.z}));
  return b;
}

/// A list of primitives in one frame; generators build a scene, then move it into the grid.
struct Scene {
  std::vector<Prim> prims;

  void box(const Frame& pose, double hx, double hy, double hz) { prims.push_back({Shape::Box, pose, {hx, hy, hz}}); }
  /// Box whose bottom face centre is at `pose`'s origin (objects resting on a surface).
  void box_on(const Frame& pose, double hx, double hy, double hz) { box(pose * at(0, 0, hz), hx, hy, hz); }
  void cylinder(const Frame& pose, double r_bottom, double r_top, double half_len, double inner = 0) {
    Prim p{Shape::Cylinder, pose, {r_bottom, r_bottom, half_len}};
    p.r_top = r_top;
    p.inner = inner;
    prims.push_back(p);
  }
  /// Upright cylinder standing on `pose`'s origin.
  void cylinder_on(const Frame& pose, double r, double height, double inner = 0) {
    cylinder(pose * at(0, 0, height / 2), r, r, height / 2, inner);
  }
  /// Round rod from a to b.
  void rod(V3 a, V3 b, double r) { cylinder(at(0.5 * (a + b), z_along(b - a)), r, r, norm(b - a) / 2); }
  /// Rectangular bar from a to b; its local x axis is as close to `side` as possible.
  void bar(V3 a, V3 b, double hw, double hd, V3 side) {
    const V3 z = normalized(b - a);
    V3 x = side - dot(side, z) * z;
    if (norm(x) < 1e-9) x = z_along(z).col(0);
    x = normalized(x);
    box(at(0.5 * (a + b), from_axes(x, cross(z, x), z)), hw, hd, norm(b - a) / 2);
  }
  void ellipsoid(const Frame& pose, double rx, double ry, double rz) {
    prims.push_back({Shape::Ellipsoid, pose, {rx, ry, rz}});
  }
  void append(const Scene& other, const Frame& pose) {
    for (Prim p : other.prims) {
      p.pose = pose * p.pose;
      prims.push_back(p);
    }
  }
  void transform(const Frame& pose) {
    for (auto& p : prims) p.pose = pose * p.pose;
  }
  Box3 bounds() const {
    Box3 b;
    for (const auto& p : prims) b.add(scene3d::bounds(p));
    return b;
  }
};

/// Parts thinner than a voxel are widened so that they always hit voxel centres: a box side of at least
/// one voxel contains a voxel centre in every row across it (a naive digital plane, which no face-stepping
/// ray crosses), a radius of at least √2/2 voxel covers a voxel centre in every slice of a rod.
inline Prim widened(Prim p, double res) {
  const double half_min = 0.5 * res, r_min = 0.7072 * res;
  if (p.shape == Shape::Box) {
    p.half = {std::max(p.half.x, half_min), std::max(p.half.y, half_min), std::max(p.half.z, half_min)};
  } else if (p.shape == Shape::Cylinder) {
    p.half.z = std::max(p.half.z, half_min);
    p.half.x = p.half.y = std::max(p.half.x, r_min);
    p.r_top = std::max(p.r_top, r_min);
    if (p.inner > 0 && p.inner > std::min(p.half.x, p.r_top) - res) p.inner = 0;  // wall below a voxel: solid
  } else {
    p.half = {std::max(p.half.x, r_min), std::max(p.half.y, r_min), std::max(p.half.z, r_min)};
  }
  return p;
}

inline bool inside(const Prim& p, V3 l) {
  switch (p.shape) {
    case Shape::Box:
      return std::fabs(l.x) <= p.half.x && std::fabs(l.y) <= p.half.y && std::fabs(l.z) <= p.half.z;
    case Shape::Cylinder: {
      if (std::fabs(l.z) > p.half.z) return false;
      const double f = (l.z + p.half.z) / (2 * p.half.z);
      const double r = p.half.x + (p.r_top - p.half.x) * f;
      const double rho2 = l.x * l.x + l.y * l.y;
      return rho2 <= r * r && (p.inner <= 0 || rho2 >= p.inner * p.inner);
    }
    case Shape::Ellipsoid: {
      const double a = l.x / p.half.x, b = l.y / p.half.y, c = l.z / p.half.z;
      return a * a + b * b + c * c <= 1.0;
    }
  }
  return false;
}

/// Marks the voxels whose centres lie in the primitive (never the floor layer cz = 0), and the voxels
/// along a line through the primitive's inside (its longest axis, or the middle of a hollow cylinder's
/// wall) so that every part is a non-empty, connected run of voxels.
inline void rasterise(World& w, const Prim& raw) {
  const GridGeometry& g = w.geometry;
  const Prim p = widened(raw, g.resolution);
  const Box3 b = bounds(p);
  auto lo_cell = [](double v, int n) { return std::max(0, std::min(n - 1, static_cast<int>(std::floor(v)))); };
  const int x0 = lo_cell(g.to_grid_x(b.lo.x), g.width), x1 = lo_cell(g.to_grid_x(b.hi.x), g.width);
  const int y0 = lo_cell(g.to_grid_y(b.lo.y), g.height), y1 = lo_cell(g.to_grid_y(b.hi.y), g.height);
  const int z0 = std::max(1, lo_cell(g.to_grid_z(b.lo.z), g.depth)), z1 = lo_cell(g.to_grid_z(b.hi.z), g.depth);
  if (b.hi.x < g.origin_x || b.hi.y < g.origin_y || b.hi.z < g.origin_z + g.resolution) return;
  for (int cz = z0; cz <= z1; ++cz)
    for (int cy = y0; cy <= y1; ++cy)
      for (int cx = x0; cx <= x1; ++cx) {
        const V3 c{g.cell_center_x(cx), g.cell_center_y(cy), g.cell_center_z(cz)};
        if (inside(p, transpose_mul(p.pose.r, c - p.pose.t))) w.cells[g.index(cx, cy, cz)] = CellState::Occupied;
      }
  // The guaranteed line of voxels.
  V3 axis{0, 0, 1}, offset{0, 0, 0};
  double half_len = p.half.z;
  if (p.shape == Shape::Cylinder) {
    if (p.inner > 0) offset = {0.5 * (p.inner + std::min(p.half.x, p.r_top)), 0, 0};
  } else if (p.half.x >= p.half.y && p.half.x >= p.half.z) {
    axis = {1, 0, 0}, half_len = p.half.x;
  } else if (p.half.y >= p.half.z) {
    axis = {0, 1, 0}, half_len = p.half.y;
  }
  const int steps = static_cast<int>(std::ceil(2 * half_len / (0.5 * g.resolution)));
  for (int i = 0; i <= steps; ++i) {
    const double s = -half_len + 2 * half_len * i / std::max(1, steps);
    const V3 q = p.pose.apply(offset + s * axis);
    int cx, cy, cz;
    if (g.cell_of(q.x, q.y, q.z, cx, cy, cz) && cz >= 1) w.cells[g.index(cx, cy, cz)] = CellState::Occupied;
  }
}

/// Frees every Occupied voxel whose six face neighbours are all Occupied, Outside or beyond the grid: no
/// ray can reach it.
inline void keep_surface(World& w) {
  const GridGeometry& g = w.geometry;
  auto blocked = [&](int x, int y, int z) { return !g.contains(x, y, z) || w.at(x, y, z) != CellState::Free; };
  std::vector<std::uint32_t> interior;
  for (int z = 1; z < g.depth; ++z)
    for (int y = 0; y < g.height; ++y)
      for (int x = 0; x < g.width; ++x)
        if (w.at(x, y, z) == CellState::Occupied && blocked(x - 1, y, z) && blocked(x + 1, y, z) &&
            blocked(x, y - 1, z) && blocked(x, y + 1, z) && blocked(x, y, z - 1) && blocked(x, y, z + 1))
          interior.push_back(g.index(x, y, z));
  for (auto i : interior) w.cells[i] = CellState::Free;
}

inline std::string metres(double v) {
  std::ostringstream os;
  os.precision(3);
  os << v;
  return os.str();
}

/// Moves a scene built around the origin (z = 0 on the floor) so that its horizontal bounding-box centre
/// lies at the grid centre shifted by up to `offset_max`, standing on the floor; throws if it cannot fit
/// with one free voxel to spare on every side and above.
inline void place_centred(Scene& s, const GridGeometry& g, double offset_max, Rng& rng, const std::string& name) {
  const double res = g.resolution;
  Box3 b;  // as rasterised: thin parts widened
  for (const auto& prim : s.prims) b.add(bounds(widened(prim, res)));
  const double need_x = b.hi.x - b.lo.x, need_y = b.hi.y - b.lo.y, need_z = b.hi.z;
  const double room_x = g.extent_x() - 2 * res, room_y = g.extent_y() - 2 * res, room_z = g.extent_z() - 2 * res;
  if (need_x > room_x || need_y > room_y || need_z > room_z)
    throw InputError("world.width/height/depth: a " + metres(g.extent_x()) + " x " + metres(g.extent_y()) + " x " +
                     metres(g.extent_z()) + " m grid is too small for this " + name + " scene (it needs " +
                     metres(need_x + 2 * res) + " x " + metres(need_y + 2 * res) + " x " + metres(need_z + 2 * res) +
                     " m); enlarge the grid or shrink the scene's sizes");
  const double sx = std::min(offset_max, 0.5 * (room_x - need_x)), sy = std::min(offset_max, 0.5 * (room_y - need_y));
  const double dx = rng.uniform(-sx, sx), dy = rng.uniform(-sy, sy);
  const double cx = g.origin_x + 0.5 * g.extent_x() + dx, cy = g.origin_y + 0.5 * g.extent_y() + dy;
  s.transform(at(cx - 0.5 * (b.lo.x + b.hi.x), cy - 0.5 * (b.lo.y + b.hi.y), g.origin_z + res));
}

// ---------------------------------------------------------------------------------------------------
// 2D footprint mask used to place objects on a surface without overlaps.

class Mask2D {
 public:
  Mask2D(double xmin, double xmax, double ymin, double ymax, double cell)
      : xmin_(xmin),
        ymin_(ymin),
        xmax_(xmax),
        ymax_(ymax),
        cell_(cell),
        nx_(std::max(1, static_cast<int>(std::ceil((xmax - xmin) / cell)))),
        ny_(std::max(1, static_cast<int>(std::ceil((ymax - ymin) / cell)))),
        m_(static_cast<std::size_t>(nx_) * ny_, 0) {}

  /// True if the rectangle (centre, half sizes, yaw) lies inside the bounds and on no marked cell.
  bool fits(double cx, double cy, double hx, double hy, double yaw) const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    const double ex = std::fabs(c) * hx + std::fabs(s) * hy, ey = std::fabs(s) * hx + std::fabs(c) * hy;
    if (cx - ex < xmin_ || cx + ex > xmax_ || cy - ey < ymin_ || cy + ey > ymax_) return false;
    bool ok = true;
    visit(cx, cy, hx, hy, yaw, [&](std::size_t i) { ok = ok && !m_[i]; });
    return ok;
  }
  void mark(double cx, double cy, double hx, double hy, double yaw) {
    visit(cx, cy, hx, hy, yaw, [&](std::size_t i) { m_[i] = 1; });
  }

 private:
  template <class F>
  void visit(double cx, double cy, double hx, double hy, double yaw, F f) const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    const double ex = std::fabs(c) * hx + std::fabs(s) * hy + cell_, ey = std::fabs(s) * hx + std::fabs(c) * hy + cell_;
    const int i0 = std::max(0, static_cast<int>(std::floor((cx - ex - xmin_) / cell_)));
    const int i1 = std::min(nx_ - 1, static_cast<int>(std::floor((cx + ex - xmin_) / cell_)));
    const int j0 = std::max(0, static_cast<int>(std::floor((cy - ey - ymin_) / cell_)));
    const int j1 = std::min(ny_ - 1, static_cast<int>(std::floor((cy + ey - ymin_) / cell_)));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const double px = xmin_ + (i + 0.5) * cell_ - cx, py = ymin_ + (j + 0.5) * cell_ - cy;
        const double lx = c * px + s * py, ly = -s * px + c * py;
        if (std::fabs(lx) <= hx + 0.5 * cell_ && std::fabs(ly) <= hy + 0.5 * cell_)
          f(static_cast<std::size_t>(j) * nx_ + i);
      }
  }
  double xmin_, ymin_, xmax_, ymax_, cell_;
  int nx_, ny_;
  std::vector<std::uint8_t> m_;
};

/// Tries up to `tries` random positions in [x0, x1] x [y0, y1] for a footprint; marks it on success.
inline bool place_on(Mask2D& mask, Rng& rng, double x0, double x1, double y0, double y1, double hx, double hy,
                     double yaw, double& x, double& y, int tries = 30) {
  for (int t = 0; t < tries; ++t) {
    x = rng.uniform(x0, x1);
    y = rng.uniform(y0, y1);
    if (mask.fits(x, y, hx, hy, yaw)) {
      mask.mark(x, y, hx, hy, yaw);
      return true;
    }
  }
  return false;
}

/// Rasterises every primitive of the scene into the world.
inline void rasterise(World& w, const Scene& scene) {
  for (const auto& prim : scene.prims) rasterise(w, prim);
}

}  // namespace explore::scene3d
