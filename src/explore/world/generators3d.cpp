#include "explore/world/generators3d.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>

#include "explore/core/error.h"
#include "explore/core/geometry.h"

namespace explore {
namespace {


double deg(double d) { return d * kPi / 180.0; }

// ---------------------------------------------------------------------------------------------------
// Small linear algebra: points, rotations, rigid poses.

struct V3 {
  double x = 0, y = 0, z = 0;
};
V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V3 operator*(double s, V3 a) { return {s * a.x, s * a.y, s * a.z}; }
double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V3 cross(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double norm(V3 a) { return std::sqrt(dot(a, a)); }
V3 normalized(V3 a) {
  const double n = norm(a);
  return n > 0 ? (1.0 / n) * a : V3{0, 0, 1};
}

/// Rotation matrix; column j is the local axis j expressed in the parent frame.
struct Mat3 {
  double m[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  V3 col(int j) const { return {m[0][j], m[1][j], m[2][j]}; }
};
V3 operator*(const Mat3& r, V3 v) {
  return {r.m[0][0] * v.x + r.m[0][1] * v.y + r.m[0][2] * v.z, r.m[1][0] * v.x + r.m[1][1] * v.y + r.m[1][2] * v.z,
          r.m[2][0] * v.x + r.m[2][1] * v.y + r.m[2][2] * v.z};
}
Mat3 operator*(const Mat3& a, const Mat3& b) {
  Mat3 c;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) c.m[i][j] = a.m[i][0] * b.m[0][j] + a.m[i][1] * b.m[1][j] + a.m[i][2] * b.m[2][j];
  return c;
}
/// R^T v: a parent-frame vector in local coordinates.
V3 transpose_mul(const Mat3& r, V3 v) {
  return {r.m[0][0] * v.x + r.m[1][0] * v.y + r.m[2][0] * v.z, r.m[0][1] * v.x + r.m[1][1] * v.y + r.m[2][1] * v.z,
          r.m[0][2] * v.x + r.m[1][2] * v.y + r.m[2][2] * v.z};
}
Mat3 from_axes(V3 x, V3 y, V3 z) {
  Mat3 r;
  const V3 c[3] = {x, y, z};
  for (int j = 0; j < 3; ++j) {
    r.m[0][j] = c[j].x;
    r.m[1][j] = c[j].y;
    r.m[2][j] = c[j].z;
  }
  return r;
}
Mat3 rot_x(double a) {
  const double c = std::cos(a), s = std::sin(a);
  return from_axes({1, 0, 0}, {0, c, s}, {0, -s, c});
}
Mat3 rot_y(double a) {
  const double c = std::cos(a), s = std::sin(a);
  return from_axes({c, 0, -s}, {0, 1, 0}, {s, 0, c});
}
Mat3 rot_z(double a) {
  const double c = std::cos(a), s = std::sin(a);
  return from_axes({c, s, 0}, {-s, c, 0}, {0, 0, 1});
}
/// A rotation whose local z axis is `dir` (any roll).
Mat3 z_along(V3 dir) {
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
Frame at(double x, double y, double z) { return {Mat3{}, {x, y, z}}; }
Frame at(V3 t, const Mat3& r = Mat3{}) { return {r, t}; }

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

V3 local_half_extent(const Prim& p) {
  if (p.shape == Shape::Cylinder) {
    const double r = std::max(p.half.x, p.r_top);
    return {r, r, p.half.z};
  }
  return p.half;
}

Box3 bounds(const Prim& p) {
  const V3 h = local_half_extent(p);
  Box3 b;
  for (int i = 0; i < 8; ++i)
    b.add(p.pose.apply({(i & 1) ? h.x : -h.x, (i & 2) ? h.y : -h.y, (i & 4) ? h.z : -h.z}));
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
    for (const auto& p : prims) b.add(explore::bounds(p));
    return b;
  }
};

/// Parts thinner than a voxel are widened so that they always hit voxel centres: a box side of at least
/// one voxel contains a voxel centre in every row across it (a naive digital plane, which no face-stepping
/// ray crosses), a radius of at least √2/2 voxel covers a voxel centre in every slice of a rod.
Prim widened(Prim p, double res) {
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

bool inside(const Prim& p, V3 l) {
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
void rasterise(World& w, const Prim& raw) {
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
void keep_surface(World& w) {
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

std::string metres(double v) {
  std::ostringstream os;
  os.precision(3);
  os << v;
  return os.str();
}

/// Moves a scene built around the origin (z = 0 on the floor) so that its horizontal bounding-box centre
/// lies at the grid centre shifted by up to `offset_max`, standing on the floor; throws if it cannot fit
/// with one free voxel to spare on every side and above.
void place_centred(Scene& s, const GridGeometry& g, double offset_max, Rng& rng, const std::string& name) {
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
      : xmin_(xmin), ymin_(ymin), xmax_(xmax), ymax_(ymax), cell_(cell),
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
bool place_on(Mask2D& mask, Rng& rng, double x0, double x1, double y0, double y1, double hx, double hy, double yaw,
              double& x, double& y, int tries = 30) {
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

// ---------------------------------------------------------------------------------------------------
// office_desk. Desk frame: origin on the floor under the desk's centre, x along the desk's width, +y
// toward the back (monitor side), −y toward the user's chair.

struct Desk {
  double w, d, h, t;
  double knee_lo, knee_hi;  ///< free x range under the desk top (between legs / panels / pedestal)
};

/// Monitor standing at `base` (a pose on the desk top; the screen faces −y): a stand base, a neck behind
/// the screen and a thin screen slab tilted back about its bottom edge, maybe with a back casing.
void build_monitor(Scene& s, const Frame& base, double mw, double mh, Rng& rng) {
  const double bh = rng.uniform(0.01, 0.02), bw = rng.uniform(0.09, 0.13), bd = rng.uniform(0.07, 0.10);
  if (rng.bernoulli(0.4)) s.cylinder_on(base, std::max(bw, bd), 2 * bh);
  else s.box_on(base, bw, bd, bh);
  const double bottom = 2 * bh + rng.uniform(0.04, 0.12);  // screen's lower edge above the desk top
  const double neck_y = 0.5 * bd, nd = 0.015;
  s.box_on(base * at(0, neck_y, bh), 0.025, nd, 0.5 * (bottom - bh + 0.4 * mh));
  const double st = rng.uniform(0.015, 0.03), tilt = rng.uniform(0.0, 0.2);
  const Frame screen = base * at(0, neck_y - nd - 0.5 * st + 0.005, bottom) * at(V3{}, rot_x(-tilt));
  s.box(screen * at(0, 0, 0.5 * mh), 0.5 * mw, 0.5 * st, 0.5 * mh);
  if (rng.bernoulli(0.5)) {  // back casing
    const double ct = rng.uniform(0.02, 0.05);
    s.box(screen * at(0, 0.5 * st + 0.5 * ct - 0.005, 0.45 * mh), 0.3 * mw, 0.5 * ct, 0.3 * mh);
  }
}

/// Articulated lamp whose base stands at (bx, by) on the desk top (z = 0 of `top`).
void build_lamp(Scene& s, const Frame& top, double bx, double by, double r, Rng& rng) {
  const double bh = rng.uniform(0.015, 0.035);
  s.cylinder_on(top * at(bx, by, 0), r, bh);
  const double phi1 = std::atan2(-by, -bx) + rng.uniform(-0.5, 0.5), a1 = rng.uniform(0.1, 0.6);
  const double len1 = rng.uniform(0.25, 0.4), arm_r = rng.uniform(0.008, 0.015);
  const V3 b{bx, by, 0.5 * bh};
  const V3 j = b + len1 * V3{std::sin(a1) * std::cos(phi1), std::sin(a1) * std::sin(phi1), std::cos(a1)};
  const double phi2 = phi1 + rng.uniform(-0.4, 0.4), len2 = rng.uniform(0.2, 0.35);
  double b2 = rng.uniform(-0.2, 0.9);  // angle below horizontal
  const double min_z = 0.2;            // keep the head above anything standing on the desk
  if (j.z - len2 * std::sin(b2) < min_z) b2 = std::asin(std::clamp((j.z - min_z) / len2, -1.0, 1.0));
  const V3 dir2{std::cos(b2) * std::cos(phi2), std::cos(b2) * std::sin(phi2), -std::sin(b2)};
  const V3 e = j + len2 * dir2;
  s.rod(top.apply(b), top.apply(j), arm_r);
  s.rod(top.apply(j), top.apply(e), arm_r);
  const V3 head_dir = normalized(dir2 + V3{0, 0, -1.5});
  const double hl = rng.uniform(0.1, 0.16), hr = rng.uniform(0.05, 0.08);
  s.cylinder(at(top.apply(e + (0.4 * hl) * head_dir), z_along(head_dir)), 0.025, hr, 0.5 * hl);
}

/// One small object on the desk top; false if no free spot was found.
bool build_clutter(Scene& s, Mask2D& mask, const Desk& desk, const Frame& top, Rng& rng) {
  static const std::array<double, 10> weights = {3, 2, 1.5, 1.5, 1, 1.5, 1, 1, 1, 0.5};
  double total = 0;
  for (double wgt : weights) total += wgt;
  double u = rng.uniform(0.0, total);
  int kind = 0;
  while (kind + 1 < static_cast<int>(weights.size()) && u >= weights[kind]) u -= weights[kind++];
  const double yaw = rng.uniform(-kPi, kPi);
  const double xr = 0.5 * desk.w, yr = 0.5 * desk.d;
  double x, y;
  auto spot = [&](double hx, double hy, double yw) {
    return place_on(mask, rng, -xr + 0.01, xr - 0.01, -yr + 0.01, yr - 0.01, hx, hy, yw, x, y, 25);
  };
  switch (kind) {
    case 0: {  // mug: hollow cylinder with a bottom and a handle
      const double r = rng.uniform(0.035, 0.05), h = rng.uniform(0.08, 0.12);
      if (!spot(r + 0.03, r + 0.03, 0)) return false;
      const Frame p = top * at(V3{x, y, 0}, rot_z(yaw));
      s.cylinder_on(p, r, h, r - 0.006);
      s.cylinder_on(p, r, 0.01);
      s.box(p * at(r + 0.012, 0, 0.55 * h), 0.008, 0.006, 0.3 * h);
      return true;
    }
    case 1: {  // stack of lying books
      const int n = static_cast<int>(rng.integer(2, 5));
      const double bw = rng.uniform(0.15, 0.30), bd = rng.uniform(0.11, 0.22);
      if (!spot(0.5 * bw + 0.02, 0.5 * bd + 0.02, yaw)) return false;
      double z = 0;
      for (int i = 0; i < n; ++i) {
        const double t = rng.uniform(0.02, 0.05), sw = bw * rng.uniform(0.8, 1.0), sd = bd * rng.uniform(0.8, 1.0);
        s.box_on(top * at(V3{x, y, z}, rot_z(yaw + rng.uniform(-0.2, 0.2))), 0.5 * sw, 0.5 * sd, 0.5 * t);
        z += t;
      }
      return true;
    }
    case 2: {  // row of standing books, maybe between bookends
      const int n = static_cast<int>(rng.integer(3, 8));
      std::vector<double> thick(n);
      double total_w = 0;
      for (auto& t : thick) total_w += (t = rng.uniform(0.02, 0.05));
      const double depth = rng.uniform(0.12, 0.2);
      const double yw = rng.uniform(-0.3, 0.3) + (rng.bernoulli(0.5) ? 0.0 : 0.5 * kPi);
      const bool ends = rng.bernoulli(0.5);
      if (!spot(0.5 * total_w + (ends ? 0.11 : 0.01), 0.5 * depth + 0.01, yw)) return false;
      const Frame row = top * at(V3{x, y, 0}, rot_z(yw));
      double bx = -0.5 * total_w;
      for (double t : thick) {
        const double h = rng.uniform(0.17, 0.28), dd = depth * rng.uniform(0.75, 1.0);
        s.box_on(row * at(bx + 0.5 * t, 0, 0), 0.5 * t, 0.5 * dd, 0.5 * h);
        bx += t;
      }
      if (ends)
        for (double sx : {-1.0, 1.0}) {
          s.box_on(row * at(sx * (0.5 * total_w + 0.006), 0, 0), 0.006, 0.5 * depth * 0.8, 0.07);
          s.box_on(row * at(sx * (0.5 * total_w + 0.05), 0, 0), 0.05, 0.5 * depth * 0.8, 0.004);
        }
      return true;
    }
    case 3: {  // bottle: body and neck
      const double r = rng.uniform(0.03, 0.045), h = rng.uniform(0.18, 0.3);
      if (!spot(r + 0.02, r + 0.02, 0)) return false;
      const Frame p = top * at(x, y, 0);
      s.cylinder_on(p, r, 0.7 * h);
      s.cylinder(p * at(0, 0, 0.7 * h + 0.04), r, 0.4 * r, 0.04);
      s.cylinder_on(p * at(0, 0, 0.7 * h + 0.08), 0.4 * r, std::max(0.03, 0.3 * h - 0.08));
      return true;
    }
    case 4: {  // phone
      if (!spot(0.04, 0.08, yaw)) return false;
      s.box_on(top * at(V3{x, y, 0}, rot_z(yaw)), 0.035, 0.075, 0.005);
      return true;
    }
    case 5: {  // box (tissues, speaker, packet)
      const double hx = rng.uniform(0.05, 0.125), hy = rng.uniform(0.04, 0.1), hz = rng.uniform(0.025, 0.1);
      if (!spot(hx + 0.01, hy + 0.01, yaw)) return false;
      s.box_on(top * at(V3{x, y, 0}, rot_z(yaw)), hx, hy, hz);
      return true;
    }
    case 6: {  // pen holder with pens sticking out
      const double r = rng.uniform(0.035, 0.05), h = rng.uniform(0.09, 0.12);
      if (!spot(r + 0.02, r + 0.02, 0)) return false;
      const Frame p = top * at(x, y, 0);
      s.cylinder_on(p, r, h, r - 0.005);
      s.cylinder_on(p, r, 0.01);
      const int pens = static_cast<int>(rng.integer(1, 4));
      for (int i = 0; i < pens; ++i) {
        const double a = rng.uniform(-kPi, kPi), lean = rng.uniform(0.05, 0.3), len = rng.uniform(0.13, 0.17);
        const V3 foot{0.4 * r * std::cos(a), 0.4 * r * std::sin(a), 0.01};
        const V3 tip = foot + len * V3{std::sin(lean) * std::cos(a), std::sin(lean) * std::sin(a), std::cos(lean)};
        s.rod(p.apply(foot), p.apply(tip), 0.004);
      }
      return true;
    }
    case 7: {  // stack of paper
      const double t = rng.uniform(0.005, 0.04);
      if (!spot(0.155, 0.16, yaw)) return false;
      s.box_on(top * at(V3{x, y, 0}, rot_z(yaw)), 0.105, 0.1485, 0.5 * t);
      return true;
    }
    case 8: {  // potted plant
      const double r = rng.uniform(0.05, 0.08), h = rng.uniform(0.08, 0.14);
      const double fr = rng.uniform(0.08, 0.14), fz = rng.uniform(0.08, 0.18);
      if (!spot(std::max(r, fr) + 0.01, std::max(r, fr) + 0.01, 0)) return false;
      const Frame p = top * at(x, y, 0);
      s.cylinder(p * at(0, 0, 0.5 * h), r, 1.25 * r, 0.5 * h);
      s.ellipsoid(p * at(0, 0, h + 0.6 * fz), fr, fr * rng.uniform(0.8, 1.0), fz);
      return true;
    }
    default: {  // laptop: base and an opened lid
      const double hx = rng.uniform(0.15, 0.18), hy = rng.uniform(0.1, 0.12);
      const double yw = rng.uniform(-0.4, 0.4);
      if (!spot(hx + 0.01, hy + 0.03, yw)) return false;
      const Frame p = top * at(V3{x, y, 0}, rot_z(yw));
      s.box_on(p, hx, hy, 0.01);
      const double open = rng.uniform(1.6, 2.0);  // angle between base and lid (radians)
      s.box(p * at(0, hy, 0.02) * at(V3{}, rot_x(-(open - 0.5 * kPi))) * at(0, 0, hy), hx, 0.005, hy);
      return true;
    }
  }
}

void build_desk_body(Scene& s, Desk& desk, Mask2D& floor, Rng& rng) {
  const double w = desk.w, d = desk.d, h = desk.h, t = desk.t;
  s.box(at(0, 0, h - 0.5 * t), 0.5 * w, 0.5 * d, 0.5 * t);
  const double post_h = h - 0.5 * t;  // legs reach into the middle of the top
  desk.knee_lo = -0.5 * w;
  desk.knee_hi = 0.5 * w;
  auto leg = [&](double x, double y, double half, bool round) {
    if (round) s.cylinder_on(at(x, y, 0), half, post_h);
    else s.box_on(at(x, y, 0), half, half, 0.5 * post_h);
    floor.mark(x, y, half + 0.02, half + 0.02, 0);
  };
  auto panel = [&](double x, double half_t, double half_d) {
    s.box_on(at(x, 0, 0), half_t, half_d, 0.5 * post_h);
    floor.mark(x, 0, half_t + 0.02, half_d + 0.02, 0);
  };
  const int style = static_cast<int>(rng.integer(0, 2));
  if (style == 0) {  // four legs, maybe an apron and a back crossbar
    const double half = rng.uniform(0.02, 0.035), inset = rng.uniform(0.02, 0.08);
    const bool round = rng.bernoulli(0.3);
    for (double sx : {-1.0, 1.0})
      for (double sy : {-1.0, 1.0}) leg(sx * (0.5 * w - inset - half), sy * (0.5 * d - inset - half), half, round);
    desk.knee_lo = -0.5 * w + inset + 2 * half;
    desk.knee_hi = -desk.knee_lo;
    if (rng.bernoulli(0.5)) {
      const double ah = rng.uniform(0.04, 0.09);
      s.box(at(0, 0.5 * d - inset - half, h - t - 0.5 * ah), 0.5 * w - inset, 0.01, 0.5 * ah);
      s.box(at(0, -(0.5 * d - inset - half), h - t - 0.5 * ah), 0.5 * w - inset, 0.01, 0.5 * ah);
    }
    if (rng.bernoulli(0.5)) {  // crossbar between the back legs
      s.box(at(0, 0.5 * d - inset - half, rng.uniform(0.1, 0.35)), 0.5 * w - inset - half, 0.012, 0.02);
      floor.mark(0, 0.5 * d - inset - half, 0.5 * w, 0.04, 0);
    }
  } else {
    const double pt = rng.uniform(0.01, 0.02), inset = rng.uniform(0.0, 0.04);
    const double half_d = 0.5 * d - rng.uniform(0.0, 0.04);
    const int pedestal_side = style == 2 ? (rng.bernoulli(0.5) ? 1 : -1) : 0;
    const double pw = rng.uniform(0.38, 0.46);
    for (int sx : {-1, 1}) {
      if (sx == pedestal_side) {  // drawer pedestal with drawer fronts and handles
        const double px = sx * (0.5 * w - inset - 0.5 * pw);
        s.box_on(at(px, 0, 0), 0.5 * pw, half_d, 0.5 * post_h);
        floor.mark(px, -0.03, 0.5 * pw + 0.02, half_d + 0.05, 0);
        const int drawers = static_cast<int>(rng.integer(2, 4));
        const double dh = (h - t - 0.08) / drawers;
        for (int k = 0; k < drawers; ++k) {
          const double zc = 0.06 + (k + 0.5) * dh;
          s.box(at(px, -half_d - 0.008, zc), 0.5 * pw - 0.02, 0.008, 0.5 * dh - 0.012);
          s.box(at(px, -half_d - 0.025, zc + 0.25 * dh), 0.05, 0.01, 0.008);
        }
        if (sx < 0) desk.knee_lo = -0.5 * w + inset + pw;
        else desk.knee_hi = 0.5 * w - inset - pw;
      } else {
        const double x = sx * (0.5 * w - inset - pt);
        panel(x, pt, half_d);
        if (sx < 0) desk.knee_lo = std::max(desk.knee_lo, x + pt);
        else desk.knee_hi = std::min(desk.knee_hi, x - pt);
      }
    }
    if (rng.bernoulli(0.7)) {  // modesty panel at the back
      const double mh = rng.uniform(0.3, 0.5), y = 0.5 * d - rng.uniform(0.03, 0.12);
      s.box(at(0.5 * (desk.knee_lo + desk.knee_hi), y, h - 0.5 * t - 0.5 * mh), 0.5 * (desk.knee_hi - desk.knee_lo) + 0.01,
            0.01, 0.5 * mh);
      floor.mark(0, y, 0.5 * w, 0.04, 0);
    }
  }
}

void build_chair(Scene& s, const Desk& desk, Mask2D& floor, Rng& rng) {
  const double sw = rng.uniform(0.42, 0.52), sd = rng.uniform(0.40, 0.48), st = rng.uniform(0.05, 0.09);
  const double sh = rng.uniform(0.42, 0.52);
  const bool office = rng.bernoulli(0.6), arms = office && rng.bernoulli(0.5);
  const double yaw = rng.uniform(-0.6, 0.6);
  const double xr = std::max(0.0, 0.5 * desk.w - 0.4);
  const double x = rng.uniform(-xr, xr);
  const double front = 0.5 * sd * std::cos(yaw) + 0.5 * sw * std::fabs(std::sin(yaw));
  const double side = 0.5 * sw * std::cos(yaw) + 0.5 * sd * std::fabs(std::sin(yaw)) + (office ? 0.05 : 0.0);
  double tuck = rng.uniform(-0.3, 0.12);  // how far the seat's front reaches under the desk
  if (arms || x - side < desk.knee_lo + 0.02 || x + side > desk.knee_hi - 0.02) tuck = std::min(tuck, -0.05);
  const double y = -0.5 * desk.d + tuck - front;
  const Frame c = at(V3{x, y, 0}, rot_z(yaw));  // chair frame: +y toward the desk, back at −y
  s.box(c * at(0, 0, sh - 0.5 * st), 0.5 * sw, 0.5 * sd, 0.5 * st);
  const double bh = rng.uniform(0.35, 0.6), bt = rng.uniform(0.03, 0.06), bw = sw * rng.uniform(0.8, 1.0);
  const double recline = office ? rng.uniform(0.05, 0.3) : rng.uniform(0.0, 0.12);
  const double gap = rng.uniform(0.03, 0.12);
  const Frame pivot = c * at(0, -0.5 * sd + 0.5 * bt, sh - 0.5 * st) * at(V3{}, rot_x(recline));
  s.box(pivot * at(0, 0, gap + 0.5 * bh), 0.5 * bw, 0.5 * bt, 0.5 * bh);
  double reach = 0;  // footprint radius of the base
  if (office) {
    s.box_on(pivot, 0.03, 0.5 * bt, 0.5 * (gap + 0.05));  // spine
    const double col_r = rng.uniform(0.025, 0.035), arm_len = rng.uniform(0.28, 0.34), arm_z = rng.uniform(0.06, 0.1);
    s.cylinder(c * at(0, 0, 0.5 * (arm_z + sh - st)), col_r, col_r, 0.5 * (sh - st - arm_z) + 0.01);
    s.cylinder(c * at(0, 0, sh - st - 0.04), 0.05, 0.05, 0.04);
    const double a0 = rng.uniform(0.0, 2 * kPi / 5);
    for (int k = 0; k < 5; ++k) {
      const double a = a0 + k * 2 * kPi / 5;
      const V3 dir{std::cos(a), std::sin(a), 0};
      s.bar(c.apply(V3{0, 0, arm_z}), c.apply((arm_len * dir) + V3{0, 0, arm_z}), 0.02, 0.02, {0, 0, 1});
      const V3 end = c.apply(arm_len * dir);
      s.box_on(at(end, rot_z(a + yaw)), 0.025, 0.015, 0.5 * arm_z);  // caster
    }
    reach = arm_len + 0.03;
    if (arms)
      for (double sx : {-1.0, 1.0}) {
        const double ah = rng.uniform(0.18, 0.25);
        s.box_on(c * at(sx * (0.5 * sw - 0.02), -0.05, sh - 0.5 * st), 0.015, 0.025, 0.5 * ah);
        s.box(c * at(sx * (0.5 * sw - 0.02), -0.02, sh - 0.5 * st + ah), 0.03, rng.uniform(0.1, 0.14), 0.015);
      }
  } else {
    const double lh = rng.uniform(0.015, 0.022);
    const bool round = rng.bernoulli(0.3);
    for (double sx : {-1.0, 1.0}) {
      for (double sy : {-1.0, 1.0}) {
        const Frame foot = c * at(sx * (0.5 * sw - lh - 0.01), sy * (0.5 * sd - lh - 0.01), 0);
        if (round) s.cylinder_on(foot, lh, sh - 0.5 * st);
        else s.box_on(foot, lh, lh, 0.5 * (sh - 0.5 * st));
      }
      s.box_on(pivot * at(sx * (0.5 * bw - lh), 0, 0), lh, 0.5 * bt, 0.5 * (gap + bh));  // back posts
    }
  }
  const double c_ = std::cos(yaw), s_ = std::sin(yaw);
  const double hx = std::max(0.5 * sw, reach) + 0.03, hy = std::max(0.5 * sd + 0.05, reach) + 0.03;
  floor.mark(x + (-s_) * (-0.05), y + c_ * (-0.05), hx, hy + 0.05, yaw);
}

/// A bin, PC tower or carton on the floor next to or under the desk.
bool build_floor_item(Scene& s, const Desk& desk, Mask2D& floor, Rng& rng) {
  const int kind = static_cast<int>(rng.integer(0, 2));
  const double under = desk.h - desk.t - 0.1;  // below an apron
  double hx, hy, hz;
  if (kind == 0) hx = hy = rng.uniform(0.12, 0.17), hz = 0.5 * rng.uniform(0.25, 0.4);
  else if (kind == 1) hx = rng.uniform(0.09, 0.11), hy = rng.uniform(0.2, 0.25), hz = 0.5 * rng.uniform(0.38, 0.48);
  else hx = rng.uniform(0.15, 0.25), hy = rng.uniform(0.15, 0.25), hz = 0.5 * rng.uniform(0.15, 0.45);
  const double yaw = kind == 1 ? rng.uniform(-0.2, 0.2) : rng.uniform(-kPi, kPi);
  for (int t = 0; t < 30; ++t) {
    const double x = rng.uniform(-0.5 * desk.w - 0.3, 0.5 * desk.w + 0.3);
    const double y = rng.uniform(-0.5 * desk.d - 0.35, 0.5 * desk.d - hy - 0.02);
    // Under the desk top only where the item is lower than its underside.
    const double ext = std::max(hx, hy) * 1.42;
    const bool below_top = std::fabs(x) < 0.5 * desk.w + ext && y > -0.5 * desk.d - ext;
    if (below_top && 2 * hz > under) continue;
    if (!floor.fits(x, y, hx + 0.02, hy + 0.02, yaw)) continue;
    floor.mark(x, y, hx + 0.02, hy + 0.02, yaw);
    const Frame p = at(V3{x, y, 0}, rot_z(yaw));
    if (kind == 0) {
      s.cylinder(p * at(0, 0, hz), 0.85 * hx, hx, hz, hx - 0.01);
      s.cylinder_on(p, 0.85 * hx, 0.01);
    } else if (kind == 1) {
      s.box_on(p, hx, hy, hz);
      s.box(p * at(0, -hy - 0.01, 1.7 * hz), 0.6 * hx, 0.01, 0.1 * hz);  // drive bay
    } else {
      s.box_on(p, hx, hy, hz);
    }
    return true;
  }
  return false;
}

Scene build_office_desk(const OfficeDeskConfig& p, Rng& rng) {
  Scene s;
  Desk desk{};
  desk.w = rng.uniform(p.desk_width_min, p.desk_width_max);
  desk.d = rng.uniform(p.desk_depth_min, p.desk_depth_max);
  desk.h = rng.uniform(p.desk_height_min, p.desk_height_max);
  desk.t = rng.uniform(0.025, 0.045);
  const double w = desk.w, d = desk.d;
  Mask2D floor(-0.5 * w - 0.6, 0.5 * w + 0.6, -0.5 * d - 1.4, 0.5 * d + 0.05, 0.02);
  build_desk_body(s, desk, floor, rng);
  const Frame top = at(0, 0, desk.h);
  Mask2D mask(-0.5 * w, 0.5 * w, -0.5 * d, 0.5 * d, 0.02);

  // Monitor(s) toward the back, keyboard (and mouse) in front of them.
  double mw = rng.uniform(p.monitor_width_min, p.monitor_width_max);
  const double mh = rng.uniform(p.monitor_height_min, p.monitor_height_max);
  const bool dual = rng.bernoulli(p.dual_monitor_probability) && 2 * mw + 0.25 <= w;
  mw = std::min(mw, w - 0.1);
  const double mon_y = 0.5 * d - rng.uniform(0.12, 0.2);
  const double slack = std::max(0.0, 0.5 * w - (dual ? mw + 0.05 : 0.5 * mw) - 0.05);
  const double mon_x = rng.uniform(-std::min(slack, 0.2), std::min(slack, 0.2));
  if (dual) {
    const double turn = rng.uniform(0.15, 0.35);
    for (double sx : {-1.0, 1.0}) {
      const double cx = mon_x + sx * (0.5 * mw + 0.02) * std::cos(turn), yaw = -sx * turn;
      build_monitor(s, top * at(V3{cx, mon_y, 0}, rot_z(yaw)), mw, mh, rng);
      mask.mark(cx, mon_y - 0.02, 0.5 * mw + 0.02, 0.14, yaw);
    }
  } else {
    const double yaw = rng.uniform(-0.25, 0.25);
    build_monitor(s, top * at(V3{mon_x, mon_y, 0}, rot_z(yaw)), mw, mh, rng);
    mask.mark(mon_x, mon_y - 0.02, 0.5 * mw + 0.02, 0.14, yaw);
  }
  {
    const double kw = rng.uniform(0.18, 0.23), kd = rng.uniform(0.06, 0.085), kh = rng.uniform(0.01, 0.0175);
    const double yaw = rng.uniform(-0.15, 0.15);
    double kx, ky;
    const double y_lo = -0.5 * d + kd + 0.03, y_hi = std::max(y_lo, mon_y - 0.2 - kd);
    if (place_on(mask, rng, mon_x - 0.12, mon_x + 0.12, y_lo, std::min(y_hi, y_lo + 0.2), kw + 0.01, kd + 0.01, yaw, kx,
                 ky)) {
      s.box_on(top * at(V3{kx, ky, 0}, rot_z(yaw)), kw, kd, kh);
      if (rng.bernoulli(0.7)) {
        double mx, my;
        if (place_on(mask, rng, kx + kw + 0.06, kx + kw + 0.15, ky - 0.05, ky + 0.05, 0.04, 0.06, 0, mx, my, 10))
          s.box_on(top * at(V3{mx, my, 0}, rot_z(rng.uniform(-0.3, 0.3))), 0.03, 0.05, 0.015);
      }
    }
  }
  if (rng.bernoulli(p.lamp_probability)) {
    const double r = rng.uniform(0.06, 0.09), sx = rng.bernoulli(0.5) ? 1.0 : -1.0;
    const double bx = sx * (0.5 * w - r - rng.uniform(0.02, 0.1)), by = 0.5 * d - r - rng.uniform(0.02, 0.1);
    if (mask.fits(bx, by, r, r, 0)) {
      mask.mark(bx, by, r, r, 0);
      build_lamp(s, top, bx, by, r, rng);
    }
  }
  const int clutter = static_cast<int>(rng.integer(p.clutter_min, p.clutter_max));
  for (int i = 0; i < clutter; ++i) build_clutter(s, mask, desk, top, rng);
  if (rng.bernoulli(p.chair_probability)) build_chair(s, desk, floor, rng);
  const int floor_items = static_cast<int>(rng.integer(p.floor_clutter_min, p.floor_clutter_max));
  for (int i = 0; i < floor_items; ++i) build_floor_item(s, desk, floor, rng);
  s.transform(at(V3{}, rot_z(rng.uniform(-kPi, kPi))));
  return s;
}

// ---------------------------------------------------------------------------------------------------
// ladder. Ladder frame: origin on the floor, x along the rungs, sections lean in the y–z plane.

struct Section {
  V3 bottom;          ///< centre between the rails' feet
  V3 up;              ///< unit direction along the rails (in the y–z plane)
  double length;      ///< along `up`
  double w_bottom, w_top;
};

V3 rail_point(const Section& sec, double sx, double s) {
  const double w = sec.w_bottom + (sec.w_top - sec.w_bottom) * s / sec.length;
  return sec.bottom + s * sec.up + V3{sx * 0.5 * w, 0, 0};
}

void build_rails(Scene& sc, const Section& sec, double rw, double rd, bool feet) {
  for (double sx : {-1.0, 1.0}) {
    sc.bar(rail_point(sec, sx, 0), rail_point(sec, sx, sec.length), 0.5 * rw, 0.5 * rd, V3{1, 0, 0});
    if (feet) sc.box_on(at(rail_point(sec, sx, 0) + V3{0, 0, 0}), 0.5 * rw + 0.01, 0.5 * rd + 0.015, 0.02);
  }
}

void build_rungs(Scene& sc, const Section& sec, int n, bool flat, double s0, double s1, double rw, Rng& rng) {
  const double rr = rng.uniform(0.014, 0.02), step_d = rng.uniform(0.04, 0.06), step_t = rng.uniform(0.01, 0.016);
  for (int k = 0; k < n; ++k) {
    const double s = n == 1 ? 0.5 * (s0 + s1) : s0 + (s1 - s0) * k / (n - 1);
    const V3 a = rail_point(sec, -1, s), b = rail_point(sec, 1, s);
    if (flat) sc.box(at(0.5 * (a + b)), 0.5 * norm(b - a) + 0.5 * rw, step_d, step_t);
    else sc.rod(a, b, rr);
  }
}

Scene build_ladder(const LadderConfig& p, Rng& rng) {
  Scene sc;
  const double H = rng.uniform(p.height_min, p.height_max);
  const double W = rng.uniform(p.width_min, p.width_max);
  const int n = static_cast<int>(rng.integer(p.rungs_min, p.rungs_max));
  const double rd = rng.uniform(p.rail_depth_min, p.rail_depth_max), rw = rng.uniform(0.025, 0.04);
  const bool flat = rng.bernoulli(p.flat_step_probability), feet = rng.bernoulli(0.6);
  if (rng.bernoulli(p.a_frame_probability)) {
    const double a1 = deg(rng.uniform(p.spread_min_deg, p.spread_max_deg));
    const double a2 = deg(rng.uniform(p.spread_min_deg, p.spread_max_deg));
    const double cap_h = rng.uniform(0.04, 0.07), top_z = H - cap_h;
    const double wt = W * (1.0 - rng.uniform(0.0, p.taper_max));
    const Section front{{0, -top_z * std::tan(a1), 0}, {0, std::sin(a1), std::cos(a1)}, top_z / std::cos(a1), W, wt};
    const Section back{{0, top_z * std::tan(a2), 0}, {0, -std::sin(a2), std::cos(a2)}, top_z / std::cos(a2), W, wt};
    build_rails(sc, front, rw, rd, feet);
    build_rails(sc, back, rw, rd, feet);
    const double s0 = rng.uniform(0.2, 0.3), s1 = front.length - rng.uniform(0.1, 0.2);
    build_rungs(sc, front, n, flat, s0, std::max(s0, s1), rw, rng);
    const int braces = static_cast<int>(rng.integer(0, 2));
    for (int k = 0; k < braces; ++k) {
      const double s = back.length * (k + 1) / (braces + 1.0);
      sc.rod(rail_point(back, -1, s), rail_point(back, 1, s), 0.012);
    }
    sc.box(at(0, 0, H - 0.5 * cap_h), 0.5 * wt + rw + 0.02, rng.uniform(0.06, 0.12), 0.5 * cap_h);  // top cap
    if (rng.bernoulli(0.8)) {  // spreader bars
      const double sf = front.length * rng.uniform(0.4, 0.55), sb = sf * std::cos(a1) / std::cos(a2);
      for (double sx : {-1.0, 1.0}) sc.bar(rail_point(front, sx, sf), rail_point(back, sx, sb), 0.008, 0.015, {1, 0, 0});
    }
    if (rng.bernoulli(0.3)) {  // paint shelf hinged on the back rails
      const double sb = back.length * rng.uniform(0.7, 0.8);
      const V3 a = rail_point(back, -1, sb), b = rail_point(back, 1, sb);
      sc.box(at(0.5 * (a + b) + V3{0, -0.1, 0}), 0.5 * norm(b - a), 0.11, 0.01);
    }
  } else {
    const double tilt = deg(rng.uniform(p.tilt_min_deg, p.tilt_max_deg));
    const V3 up{0, std::sin(tilt), std::cos(tilt)};
    const double L = H / std::cos(tilt);
    if (rng.bernoulli(p.extension_probability)) {
      // Base section and a fly section in front of it (offset across the ladder plane), overlapping.
      const V3 normal = cross(V3{1, 0, 0}, up);  // points to −y·cos + z·sin… across the plane
      const double l1 = L * rng.uniform(0.55, 0.75), f0 = L * rng.uniform(0.3, 0.45);
      const Section base{{0, 0, 0}, up, l1, W, W};
      const Section fly{rd * normal + f0 * up, up, L - f0, W, W};
      build_rails(sc, base, rw, rd, feet);
      build_rails(sc, fly, rw, rd, false);
      const int n1 = std::max(1, static_cast<int>(std::lround(n * l1 / (l1 + L - f0))));
      const int n2 = std::max(1, n - n1);
      build_rungs(sc, base, n1, flat, 0.25, l1 - 0.12, rw, rng);
      build_rungs(sc, fly, n2, flat, 0.15, fly.length - 0.12, rw, rng);
      for (double sx : {-1.0, 1.0}) {  // guide brackets holding the fly section
        const V3 a = rail_point(base, sx, l1 - 0.04);
        sc.bar(a, a + rd * normal, 0.5 * rw + 0.01, 0.03, {1, 0, 0});
      }
    } else {
      const double wt = W * (1.0 - rng.uniform(0.0, p.taper_max));
      const Section sec{{0, 0, 0}, up, L, W, wt};
      build_rails(sc, sec, rw, rd, feet);
      const double s0 = rng.uniform(0.2, 0.3), s1 = L - rng.uniform(0.08, 0.2);
      build_rungs(sc, sec, n, flat, s0, std::max(s0, s1), rw, rng);
    }
  }
  sc.transform(at(V3{}, rot_z(rng.uniform(-kPi, kPi))));
  return sc;
}

// ---------------------------------------------------------------------------------------------------
// construction_site. Each object is built around its own origin on the floor, then placed.

void build_pallets(Scene& s, const ConstructionSiteConfig& p, Rng& rng) {
  const int k = static_cast<int>(rng.integer(1, p.pallet_stack_max));
  const double L = 1.2, W = rng.bernoulli(0.7) ? 0.8 : 1.0;
  double z = 0;
  for (int i = 0; i < k; ++i) {
    const Frame base = at(V3{rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05), z}, rot_z(rng.uniform(-0.08, 0.08)));
    for (double y : {-0.5 * W + 0.05, 0.0, 0.5 * W - 0.05}) {
      s.box_on(base * at(0, y, 0), 0.5 * L, 0.05, 0.011);  // bottom boards
      for (double x : {-0.5 * L + 0.07, 0.0, 0.5 * L - 0.07}) s.box_on(base * at(x, y, 0.022), 0.07, 0.05, 0.039);
    }
    for (double x : {-0.5 * L + 0.07, 0.0, 0.5 * L - 0.07}) s.box_on(base * at(x, 0, 0.1), 0.07, 0.5 * W, 0.011);
    for (int b = 0; b < 5; ++b) s.box_on(base * at(0, -0.5 * W + 0.06 + b * (W - 0.12) / 4, 0.122), 0.5 * L, 0.06, 0.011);
    z += 0.144;
  }
  if (rng.bernoulli(0.4))  // load: bags, bricks or a crate
    s.box_on(at(V3{0, 0, z}, rot_z(rng.uniform(-0.1, 0.1))), 0.5 * L - rng.uniform(0.0, 0.1),
             0.5 * W - rng.uniform(0.0, 0.1), 0.5 * rng.uniform(0.3, 0.8));
}

void build_pipes(Scene& s, const ConstructionSiteConfig& p, Rng& rng) {
  const int rows = static_cast<int>(rng.integer(1, 3));
  const double r = rng.uniform(p.pipe_radius_min, p.pipe_radius_max);
  const double len = rng.uniform(p.pipe_length_min, p.pipe_length_max);
  const double inner = r - std::max(0.01, 0.08 * r);
  double z0 = 0;
  if (rng.bernoulli(0.5)) {  // timber sleepers under the pile
    for (double x : {-len / 3, len / 3}) s.box_on(at(x, 0, 0), 0.05, rows * r + 0.2, 0.05);
    z0 = 0.1;
  }
  for (int row = 0; row < rows; ++row) {
    const int count = rows - row;
    for (int i = 0; i < count; ++i) {
      const double y = (i - 0.5 * (count - 1)) * 2 * r;
      const double z = z0 + r + row * std::sqrt(3.0) * r;
      s.cylinder(at(V3{rng.uniform(-0.1, 0.1), y, z}, rot_y(0.5 * kPi)), r, r, 0.5 * len, inner);
    }
  }
}

void build_barrels(Scene& s, Rng& rng) {
  const int k = static_cast<int>(rng.integer(1, 4));
  const double r = rng.uniform(0.27, 0.3), h = rng.uniform(0.85, 0.92), g = 2 * r + rng.uniform(0.0, 0.05);
  if (k == 1 && rng.bernoulli(0.3)) {  // one barrel lying on its side
    s.cylinder(at(V3{0, 0, r}, rot_x(0.5 * kPi)), r, r, 0.5 * h);
    return;
  }
  static const std::array<std::array<double, 2>, 4> layout = {{{0, 0}, {1, 0}, {0.5, 0.866}, {1.5, 0.866}}};
  for (int i = 0; i < k; ++i) {
    const auto xy = k == 4 ? std::array<double, 2>{double(i % 2), double(i / 2)} : layout[i];
    s.cylinder_on(at(xy[0] * g, xy[1] * g, 0), r, h);
    if (rng.bernoulli(0.3)) s.cylinder_on(at(xy[0] * g, xy[1] * g, h), 0.7 * r, 0.02);  // lid
  }
}

void build_block_pile(Scene& s, Rng& rng) {
  const double bl = 0.4, bw = 0.2, bh = 0.2;
  const int nx = static_cast<int>(rng.integer(2, 4)), ny = static_cast<int>(rng.integer(1, 3));
  const int layers = static_cast<int>(rng.integer(1, 4));
  for (int l = 0; l < layers; ++l) {
    const int cx = nx - l, cy = std::max(1, ny - l / 2);
    if (cx < 1) break;
    for (int i = 0; i < cx; ++i)
      for (int j = 0; j < cy; ++j) {
        if (l > 0 && rng.bernoulli(0.15)) continue;  // a missing block
        const double x = (i - 0.5 * (cx - 1)) * bl, y = (j - 0.5 * (cy - 1)) * bw;
        s.box_on(at(V3{x, y, l * bh}, rot_z(rng.uniform(-0.06, 0.06))), 0.5 * bl, 0.5 * bw, 0.5 * bh);
      }
  }
  const int loose = static_cast<int>(rng.integer(0, 3));
  for (int i = 0; i < loose; ++i) {
    const double a = rng.uniform(-kPi, kPi), dist = 0.5 * nx * bl + rng.uniform(0.1, 0.4);
    s.box_on(at(V3{dist * std::cos(a), dist * std::sin(a), 0}, rot_z(rng.uniform(-kPi, kPi))), 0.5 * bl, 0.5 * bw,
             0.5 * bh);
  }
}

void build_heap(Scene& s, Rng& rng) {  // sand or gravel: the upper half of an ellipsoid
  const double a = rng.uniform(0.6, 1.3);
  s.ellipsoid(at(0, 0, 0), a, a * rng.uniform(0.6, 1.0), rng.uniform(0.3, 0.9));
}

void build_cable_reel(Scene& s, Rng& rng) {
  const double R = rng.uniform(0.4, 0.8), half_w = 0.5 * rng.uniform(0.4, 0.9), disc = rng.uniform(0.04, 0.06);
  const double hub = R * rng.uniform(0.25, 0.4);
  const bool standing = rng.bernoulli(0.7);
  const Frame frame = standing ? at(V3{0, 0, R}, rot_y(0.5 * kPi)) : at(0, 0, half_w + disc);
  for (double sz : {-1.0, 1.0}) s.cylinder(frame * at(0, 0, sz * (half_w + 0.5 * disc)), R, R, 0.5 * disc);
  const double wound = rng.bernoulli(0.6) ? R * rng.uniform(0.5, 0.9) : hub;
  s.cylinder(frame, wound, wound, half_w);
}

void build_wall(Scene& s, const ConstructionSiteConfig& p, Rng& rng) {
  const double len = rng.uniform(p.wall_length_min, p.wall_length_max);
  const double h = rng.uniform(p.wall_height_min, p.wall_height_max), t = rng.uniform(0.19, 0.3);
  double x0 = -0.5 * len, x1 = 0.5 * len;
  if (rng.bernoulli(0.4)) {  // unfinished end: a lower step
    const double step = len * rng.uniform(0.15, 0.35), sh = h * rng.uniform(0.4, 0.8);
    s.box_on(at(x1 - 0.5 * step, 0, 0), 0.5 * step, 0.5 * t, 0.5 * sh);
    x1 -= step;
  }
  const double wl = x1 - x0;
  const double ow = std::min(rng.uniform(0.5, 1.0), wl - 0.6), oh = rng.uniform(0.5, 0.9);
  const double sill = rng.uniform(0.6, 0.9);
  if (ow > 0.3 && sill + oh <= h - 0.2 && rng.bernoulli(0.4)) {  // window opening
    const double oc = 0.5 * (x0 + x1) + rng.uniform(-0.5, 0.5) * (wl - ow - 0.6);
    const double ol = oc - 0.5 * ow, orr = oc + 0.5 * ow;
    s.box_on(at(0.5 * (x0 + ol), 0, 0), 0.5 * (ol - x0), 0.5 * t, 0.5 * h);
    s.box_on(at(0.5 * (orr + x1), 0, 0), 0.5 * (x1 - orr), 0.5 * t, 0.5 * h);
    s.box_on(at(oc, 0, 0), 0.5 * ow + 0.01, 0.5 * t, 0.5 * sill);
    s.box_on(at(oc, 0, sill + oh), 0.5 * ow + 0.01, 0.5 * t, 0.5 * (h - sill - oh));
  } else {
    s.box_on(at(0.5 * (x0 + x1), 0, 0), 0.5 * wl, 0.5 * t, 0.5 * h);
  }
}

void build_construction_site(World& w, const ConstructionSiteConfig& p, Rng& rng, Scene& site) {
  const GridGeometry& g = w.geometry;
  const double res = g.resolution;
  const double x_lo = g.origin_x + p.margin, x_hi = g.origin_x + g.extent_x() - p.margin;
  const double y_lo = g.origin_y + p.margin, y_hi = g.origin_y + g.extent_y() - p.margin;
  struct Placed {
    double x, y, r;
  };
  std::vector<Placed> placed;
  const int n = static_cast<int>(rng.integer(p.objects_min, p.objects_max));
  const bool wall = rng.bernoulli(p.wall_probability);
  for (int i = 0; i < n; ++i) {
    Scene obj;
    const int kind = (i == 0 && wall) ? 6 : static_cast<int>(rng.integer(0, 5));
    switch (kind) {
      case 0: build_pallets(obj, p, rng); break;
      case 1: build_pipes(obj, p, rng); break;
      case 2: build_barrels(obj, rng); break;
      case 3: build_block_pile(obj, rng); break;
      case 4: build_heap(obj, rng); break;
      case 5: build_cable_reel(obj, rng); break;
      default: build_wall(obj, p, rng); break;
    }
    obj.transform(at(V3{}, rot_z(rng.uniform(-kPi, kPi))));
    Box3 b = obj.bounds();
    obj.transform(at(-0.5 * (b.lo.x + b.hi.x), -0.5 * (b.lo.y + b.hi.y), 0));
    b = obj.bounds();
    const double r = 0.5 * std::hypot(b.hi.x - b.lo.x, b.hi.y - b.lo.y) + res;
    if (b.hi.z > g.extent_z() - 2 * res)
      throw InputError("world.depth: a " + metres(g.extent_z()) + " m tall grid is too low for construction_site objects " +
                       "(one is " + metres(b.hi.z) + " m tall above the floor); enlarge world.depth or lower wall_height_max");
    const double hx = std::min(0.5 * (b.hi.x - b.lo.x) + res, r), hy = std::min(0.5 * (b.hi.y - b.lo.y) + res, r);
    if (x_lo + hx > x_hi - hx || y_lo + hy > y_hi - hy) continue;
    for (int t = 0; t < 60; ++t) {
      const double x = rng.uniform(x_lo + hx, x_hi - hx), y = rng.uniform(y_lo + hy, y_hi - hy);
      bool ok = true;
      for (const auto& q : placed) ok = ok && std::hypot(x - q.x, y - q.y) >= r + q.r + p.spacing;
      if (!ok) continue;
      placed.push_back({x, y, r});
      site.append(obj, at(x, y, g.origin_z + res));
      break;
    }
  }
  if (placed.empty())
    throw InputError("world.width/height: a " + metres(g.extent_x()) + " x " + metres(g.extent_y()) +
                     " m grid leaves no room for any construction_site object inside world.construction_site.margin");
}

void require(bool ok, const std::string& field, const std::string& what) {
  if (!ok) throw InputError(field + ": " + what);
}
void require_positive(double v, const std::string& field) { require(v > 0 && std::isfinite(v), field, "must be positive"); }
void require_range(double lo, double hi, const std::string& prefix, const std::string& name) {
  require_positive(lo, prefix + name + "_min");
  require_positive(hi, prefix + name + "_max");
  require(lo <= hi, prefix + name + "_min", "must be <= " + name + "_max");
}
void require_probability(double v, const std::string& field) {
  require(v >= 0 && v <= 1, field, "must be in [0, 1]");
}
void require_counts(int lo, int hi, int min_allowed, int max_allowed, const std::string& prefix, const std::string& name) {
  require(lo >= min_allowed, prefix + name + "_min", "must be >= " + std::to_string(min_allowed));
  require(hi <= max_allowed, prefix + name + "_max", "must be <= " + std::to_string(max_allowed));
  require(lo <= hi, prefix + name + "_min", "must be <= " + name + "_max");
}

}  // namespace

const std::vector<std::string>& generator_3d_names() {
  static const std::vector<std::string> names = {"office_desk", "ladder", "construction_site"};
  return names;
}

bool is_generator_3d(const std::string& name) {
  const auto& names = generator_3d_names();
  return std::find(names.begin(), names.end(), name) != names.end();
}

static std::string unknown_3d(const std::string& name) {
  std::string list;
  for (const auto& n : generator_3d_names()) list += (list.empty() ? "" : ", ") + n;
  return "world.generator: unknown 3D generator '" + name + "' (known: " + list + ")";
}

GridDefaults default_grid_3d(const std::string& name) {
  // Large enough that views on a ring of radius up to 2 m around the scene stay inside the grid.
  if (name == "office_desk") return {120, 120, 60, 0.04};
  if (name == "ladder") return {120, 120, 65, 0.04};
  if (name == "construction_site") return {120, 120, 30, 0.1};
  throw InputError(unknown_3d(name));
}

void generate_world_3d(const std::string& name, const Generator3DParams& params, World& world, Rng& rng) {
  if (!is_generator_3d(name)) throw InputError(unknown_3d(name));
  GridGeometry& g = world.geometry;
  if (g.dims != 3) throw InputError("world.generator: '" + name + "' builds a 3D world but the grid is 2D");
  if (g.width < 3 || g.height < 3 || g.depth < 3)
    throw InputError("world.width/height/depth: a 3D world needs at least 3 voxels along each axis");
  if (!(g.resolution > 0)) throw InputError("world.resolution: must be positive");
  world.cells.assign(g.size(), CellState::Free);
  const std::size_t layer = static_cast<std::size_t>(g.width) * g.height;
  std::fill(world.cells.begin(), world.cells.begin() + static_cast<std::ptrdiff_t>(layer), CellState::Outside);
  Scene scene;
  if (name == "office_desk") {
    scene = build_office_desk(params.office_desk, rng);
    place_centred(scene, g, params.office_desk.offset_max, rng, name);
  } else if (name == "ladder") {
    scene = build_ladder(params.ladder, rng);
    place_centred(scene, g, params.ladder.offset_max, rng, name);
  } else {
    build_construction_site(world, params.construction_site, rng, scene);
  }
  for (const auto& prim : scene.prims) rasterise(world, prim);
  if (params.surface_only) keep_surface(world);
}

void validate(const Generator3DParams& params, const std::string& prefix) {
  const auto& o = params.office_desk;
  const std::string op = prefix + "office_desk.";
  require_range(o.desk_width_min, o.desk_width_max, op, "desk_width");
  require(o.desk_width_min >= 0.6, op + "desk_width_min", "must be >= 0.6 (room for a monitor and a chair)");
  require_range(o.desk_depth_min, o.desk_depth_max, op, "desk_depth");
  require(o.desk_depth_min >= 0.4, op + "desk_depth_min", "must be >= 0.4");
  require_range(o.desk_height_min, o.desk_height_max, op, "desk_height");
  require(o.desk_height_min >= 0.6, op + "desk_height_min", "must be >= 0.6 (a chair fits under the desk top)");
  require_range(o.monitor_width_min, o.monitor_width_max, op, "monitor_width");
  require_range(o.monitor_height_min, o.monitor_height_max, op, "monitor_height");
  require_probability(o.dual_monitor_probability, op + "dual_monitor_probability");
  require_probability(o.lamp_probability, op + "lamp_probability");
  require_probability(o.chair_probability, op + "chair_probability");
  require_counts(o.clutter_min, o.clutter_max, 0, 50, op, "clutter");
  require_counts(o.floor_clutter_min, o.floor_clutter_max, 0, 10, op, "floor_clutter");
  require(o.offset_max >= 0 && std::isfinite(o.offset_max), op + "offset_max", "must be >= 0");

  const auto& l = params.ladder;
  const std::string lp = prefix + "ladder.";
  require_range(l.height_min, l.height_max, lp, "height");
  require(l.height_min >= 0.5, lp + "height_min", "must be >= 0.5");
  require_range(l.width_min, l.width_max, lp, "width");
  require(l.taper_max >= 0 && l.taper_max < 0.8, lp + "taper_max", "must be in [0, 0.8)");
  require_counts(l.rungs_min, l.rungs_max, 1, 40, lp, "rungs");
  require(l.tilt_min_deg >= 0, lp + "tilt_min_deg", "must be >= 0");
  require(l.tilt_max_deg <= 45, lp + "tilt_max_deg", "must be <= 45");
  require(l.tilt_min_deg <= l.tilt_max_deg, lp + "tilt_min_deg", "must be <= tilt_max_deg");
  require_probability(l.a_frame_probability, lp + "a_frame_probability");
  require(l.spread_min_deg > 0, lp + "spread_min_deg", "must be positive");
  require(l.spread_max_deg <= 30, lp + "spread_max_deg", "must be <= 30");
  require(l.spread_min_deg <= l.spread_max_deg, lp + "spread_min_deg", "must be <= spread_max_deg");
  require_probability(l.extension_probability, lp + "extension_probability");
  require_probability(l.flat_step_probability, lp + "flat_step_probability");
  require_range(l.rail_depth_min, l.rail_depth_max, lp, "rail_depth");
  require(l.offset_max >= 0 && std::isfinite(l.offset_max), lp + "offset_max", "must be >= 0");

  const auto& c = params.construction_site;
  const std::string cp = prefix + "construction_site.";
  require_counts(c.objects_min, c.objects_max, 1, 200, cp, "objects");
  require_probability(c.wall_probability, cp + "wall_probability");
  require(c.margin >= 0 && std::isfinite(c.margin), cp + "margin", "must be >= 0");
  require(c.spacing >= 0 && std::isfinite(c.spacing), cp + "spacing", "must be >= 0");
  require(c.pallet_stack_max >= 1 && c.pallet_stack_max <= 10, cp + "pallet_stack_max", "must be in [1, 10]");
  require_range(c.pipe_radius_min, c.pipe_radius_max, cp, "pipe_radius");
  require_range(c.pipe_length_min, c.pipe_length_max, cp, "pipe_length");
  require_range(c.wall_length_min, c.wall_length_max, cp, "wall_length");
  require_range(c.wall_height_min, c.wall_height_max, cp, "wall_height");
}

}  // namespace explore
