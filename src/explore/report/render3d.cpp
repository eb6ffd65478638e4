#include "explore/report/render3d.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <memory>
#include <stdexcept>
#include <utility>

#include "explore/error.h"
#include "explore/geometry.h"
#include "explore/report/cairo_util.h"
#include "explore/sensor/traversal.h"

namespace explore {
namespace {

using V3 = std::array<double, 3>;

constexpr double kElevation = 45.0 * kPi / 180.0;
constexpr double kAzimuth = -120.0 * kPi / 180.0;
constexpr double kFovY = 40.0 * kPi / 180.0;
constexpr double kObjectFill = 0.85;  // objects' bounding box: at most this fraction of the half panel
constexpr double kNodeFill = 0.95;    // nodes: inside this fraction
constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

// Colours (0xRRGGBB, RGB24). The belief and coverage shades are scaled per face by the Lambert term.
constexpr std::uint32_t kBackground = 0xFFFFFF;
constexpr std::uint32_t kFloor = 0xDCE3EE;          // Outside voxels (the floor layer): pale blue-grey
constexpr double kBeliefGrey = 0.80;                // occupied belief voxels: grey
constexpr double kUncoveredGrey = 0.93;             // ground-truth object not yet covered: light grey
constexpr double kCovered[3] = {0.20, 0.74, 0.28};  // covered object voxels: green

double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V3 cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
V3 normalised(const V3& a) {
  const double n = std::sqrt(dot(a, a));
  return {a[0] / n, a[1] / n, a[2] / n};
}
V3 sub(const V3& a, const V3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

std::uint32_t rgb(double r, double g, double b) {
  auto c = [](double v) { return static_cast<std::uint32_t>(std::lround(255.0 * std::clamp(v, 0.0, 1.0))); };
  return (c(r) << 16) | (c(g) << 8) | c(b);
}

/// Inclusive voxel ranges along x, y, z; empty if lo > hi along any axis.
struct VoxelBox {
  int lo[3] = {0, 0, 0}, hi[3] = {-1, -1, -1};
  bool empty() const { return lo[0] > hi[0] || lo[1] > hi[1] || lo[2] > hi[2]; }
};

/// Bounding box of the voxels for which stop(index) holds.
template <class Stop>
VoxelBox bounds_of(const GridGeometry& g, Stop&& stop) {
  VoxelBox b;
  b.lo[0] = g.width, b.lo[1] = g.height, b.lo[2] = g.depth;
  std::uint32_t idx = 0;
  for (int cz = 0; cz < g.depth; ++cz)
    for (int cy = 0; cy < g.height; ++cy)
      for (int cx = 0; cx < g.width; ++cx, ++idx)
        if (stop(idx)) {
          b.lo[0] = std::min(b.lo[0], cx), b.hi[0] = std::max(b.hi[0], cx);
          b.lo[1] = std::min(b.lo[1], cy), b.hi[1] = std::max(b.hi[1], cy);
          b.lo[2] = std::min(b.lo[2], cz), b.hi[2] = std::max(b.hi[2], cz);
        }
  return b;
}

/// What a pixel's ray hit first: a voxel (kNone: nothing) and its brightness (Lambert term of the face
/// times the voxel edge darkening).
struct PixelHit {
  std::uint32_t cell = kNone;
  float shade = 1.0f;
  double distance = std::numeric_limits<double>::infinity();  ///< from the eye, metres
};

/// Casts the camera's pixel rays through the grid. traverse_ray_3d needs a start inside the grid, so
/// each ray is first clipped (slab test) to a box of voxels that can stop it, and starts just inside.
class Raycaster {
 public:
  Raycaster(const GridGeometry& g, const ViewCamera3d& cam) : g_(g), eye_(cam.eye) {
    // Lambert shading with a fixed light from above, a little from the camera's side.
    const V3 light = normalised({-0.2, -0.55, 1.0});
    for (int k = 0; k < 3; ++k)
      for (int s = 0; s < 2; ++s) {
        V3 n{0, 0, 0};
        n[k] = s == 0 ? 1.0 : -1.0;
        face_shade_[k][s] = static_cast<float>(0.25 + 0.75 * std::max(0.0, dot(n, light)));
      }
    // Voxel edges are darkened when a voxel is large enough on screen for them to read as edges.
    const V3 off = sub(cam.eye, cam.target);
    const double voxel_px = cam.focal * g.resolution / std::sqrt(dot(off, off));
    edge_ = voxel_px >= 7.0 ? std::min(0.1, 0.9 / voxel_px) : 0.0;
    rays_.reserve(static_cast<std::size_t>(cam.width) * cam.height);
    for (int j = 0; j < cam.height; ++j)
      for (int i = 0; i < cam.width; ++i) rays_.push_back(cam.ray(i + 0.5, j + 0.5));
  }

  std::size_t size() const { return rays_.size(); }

  /// The nearer of the first hits in two boxes that together contain every voxel stop() holds for
  /// (the objects and the floor: one box around both would make rays beside the objects cross the
  /// whole empty height above the floor).
  template <class Stop>
  PixelHit cast(std::size_t p, const VoxelBox& a, const VoxelBox& b, Stop&& stop) const {
    const PixelHit ha = cast(p, a, stop), hb = cast(p, b, stop);
    return hb.distance < ha.distance ? hb : ha;
  }

  /// The first voxel along pixel `p`'s ray for which stop(cell index) holds; `box` must contain every
  /// such voxel.
  template <class Stop>
  PixelHit cast(std::size_t p, const VoxelBox& box, Stop&& stop) const {
    PixelHit hit;
    if (box.empty()) return hit;
    const V3& d = rays_[p];
    const double origin[3] = {g_.origin_x, g_.origin_y, g_.origin_z};
    double lo[3], hi[3];
    for (int k = 0; k < 3; ++k)
      lo[k] = origin[k] + box.lo[k] * g_.resolution, hi[k] = origin[k] + (box.hi[k] + 1) * g_.resolution;
    // Slab test.
    double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
    int axis = -1;
    for (int k = 0; k < 3; ++k) {
      if (std::abs(d[k]) < 1e-12) {
        if (eye_[k] <= lo[k] || eye_[k] >= hi[k]) return hit;
        continue;
      }
      double a = (lo[k] - eye_[k]) / d[k], b = (hi[k] - eye_[k]) / d[k];
      if (a > b) std::swap(a, b);
      if (a > t0) t0 = a, axis = k;
      t1 = std::min(t1, b);
      if (t0 >= t1) return hit;
    }
    // Start just inside the box, clamped so that rounding cannot put the start outside it.
    const double eps = 1e-6 * g_.resolution;
    double s[3];
    for (int k = 0; k < 3; ++k) s[k] = std::clamp(eye_[k] + d[k] * (t0 + eps), lo[k] + eps, hi[k] - eps);
    int prev[3] = {0, 0, 0};
    bool first = true;
    double at = 0.0;
    traverse_ray_3d(g_, s[0], s[1], s[2], d[0], d[1], d[2], t1 - t0, [&](int cx, int cy, int cz, double t) {
      if (!first) axis = cx != prev[0] ? 0 : cy != prev[1] ? 1 : 2;
      first = false;
      prev[0] = cx, prev[1] = cy, prev[2] = cz;
      const std::uint32_t idx = g_.index(cx, cy, cz);
      if (!stop(idx)) return true;
      hit.cell = idx;
      at = t;
      return false;
    });
    if (hit.cell == kNone) return hit;
    hit.distance = t0 + eps + at;
    if (axis < 0) {  // the camera is inside the box and the first voxel stops the ray: face by largest component
      axis = 0;
      for (int k = 1; k < 3; ++k)
        if (std::abs(d[k]) > std::abs(d[axis])) axis = k;
    }
    // The face looking at the ray: normal −sign(d[axis]) along axis.
    float shade = face_shade_[axis][d[axis] > 0 ? 1 : 0];
    if (edge_ > 0) {
      const double q[3] = {g_.to_grid_x(s[0] + d[0] * at), g_.to_grid_y(s[1] + d[1] * at),
                           g_.to_grid_z(s[2] + d[2] * at)};
      for (int k = 0; k < 3; ++k) {
        if (k == axis) continue;
        const double f = std::clamp(q[k] - prev[k], 0.0, 1.0);
        if (f < edge_ || f > 1.0 - edge_) {
          shade *= 0.8f;
          break;
        }
      }
    }
    hit.shade = shade;
    return hit;
  }

 private:
  const GridGeometry& g_;
  V3 eye_;
  std::vector<V3> rays_;  // unit direction per pixel, row-major
  float face_shade_[3][2];
  double edge_ = 0.0;
};

/// Copies a row-major RGB24 pixel buffer into a new Cairo image surface.
SurfacePtr to_surface(const std::vector<std::uint32_t>& pixels, int width, int height) {
  SurfacePtr s(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height), &cairo_surface_destroy);
  cairo_surface_flush(s.get());
  unsigned char* data = cairo_image_surface_get_data(s.get());
  const int stride = cairo_image_surface_get_stride(s.get());
  for (int j = 0; j < height; ++j) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::size_t>(j) * stride);
    std::copy_n(pixels.begin() + static_cast<std::ptrdiff_t>(j) * width, width, row);
  }
  cairo_surface_mark_dirty(s.get());
  return s;
}

void check_instance(const ProblemInstance& instance) {
  if (!instance.world) throw InputError("draw_snapshots_3d: the instance has no world");
  const auto& g = instance.world->geometry;
  if (!g.volumetric() || g.depth < 1)
    throw InputError("draw_snapshots_3d: world " + instance.world->source + " is not 3D (dims " +
                     std::to_string(g.dims) + ")");
  if (instance.world->cells.size() != g.size())
    throw std::logic_error("draw_snapshots_3d: world cells do not match the grid");
}

}  // namespace

bool ViewCamera3d::project(double x, double y, double z, double& u, double& v) const {
  const V3 p = sub({x, y, z}, eye);
  const double depth = dot(p, forward);
  if (depth <= 1e-9) return false;
  u = width / 2.0 + focal * dot(p, right) / depth;
  v = height / 2.0 - focal * dot(p, up) / depth;
  return true;
}

std::array<double, 3> ViewCamera3d::ray(double u, double v) const {
  const double a = (u - width / 2.0) / focal, b = -(v - height / 2.0) / focal;
  return normalised({forward[0] + a * right[0] + b * up[0], forward[1] + a * right[1] + b * up[1],
                     forward[2] + a * right[2] + b * up[2]});
}

void object_bounds_3d(const ProblemInstance& instance, std::array<double, 3>& lo, std::array<double, 3>& hi) {
  check_instance(instance);
  const World& w = *instance.world;
  const auto& g = w.geometry;
  int mn[3] = {g.width, g.height, g.depth}, mx[3] = {-1, -1, -1};
  auto add = [&](std::uint32_t idx) {
    int c[3];
    g.coords(idx, c[0], c[1], c[2]);
    for (int k = 0; k < 3; ++k) mn[k] = std::min(mn[k], c[k]), mx[k] = std::max(mx[k], c[k]);
  };
  if (!instance.object_cells.empty()) {
    for (std::uint32_t idx : instance.object_cells)
      if (idx < w.cells.size()) add(idx);
  } else {
    for (std::size_t i = 0; i < w.cells.size(); ++i)
      if (w.cells[i] == CellState::Occupied) add(static_cast<std::uint32_t>(i));
  }
  if (mx[0] < 0) mn[0] = mn[1] = mn[2] = 0, mx[0] = g.width - 1, mx[1] = g.height - 1, mx[2] = g.depth - 1;
  lo = {g.origin_x + mn[0] * g.resolution, g.origin_y + mn[1] * g.resolution, g.origin_z + mn[2] * g.resolution};
  hi = {g.origin_x + (mx[0] + 1) * g.resolution, g.origin_y + (mx[1] + 1) * g.resolution,
        g.origin_z + (mx[2] + 1) * g.resolution};
}

ViewCamera3d snapshot_camera_3d(const ProblemInstance& instance, int width, int height) {
  V3 lo, hi;
  object_bounds_3d(instance, lo, hi);
  ViewCamera3d cam;
  cam.width = width;
  cam.height = height;
  cam.target = {(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2};
  const V3 back = {std::cos(kElevation) * std::cos(kAzimuth), std::cos(kElevation) * std::sin(kAzimuth),
                   std::sin(kElevation)};
  cam.forward = {-back[0], -back[1], -back[2]};
  cam.right = normalised(cross(cam.forward, {0, 0, 1}));
  cam.up = cross(cam.right, cam.forward);
  cam.focal = (height / 2.0) / std::tan(kFovY / 2);

  // Distance: with the eye at target − d·forward, a point p at (a, b, c) = (p − target)·(right,
  // forward, up) projects to u − W/2 = f·a/(b + d), so it fits within a fraction m of the half panel
  // once d ≥ f·|a|/(m·W/2) − b (and likewise for c); take the largest requirement.
  const double near = 0.05 * std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  double d = 0.0;
  auto fit = [&](const V3& p, double m) {
    const V3 q = sub(p, cam.target);
    const double a = dot(q, cam.right), b = dot(q, cam.forward), c = dot(q, cam.up);
    d = std::max({d, cam.focal * std::abs(a) / (m * width / 2.0) - b, cam.focal * std::abs(c) / (m * height / 2.0) - b,
                  near - b});
  };
  for (int corner = 0; corner < 8; ++corner)
    fit({corner & 1 ? hi[0] : lo[0], corner & 2 ? hi[1] : lo[1], corner & 4 ? hi[2] : lo[2]}, kObjectFill);
  for (const Pose& n : instance.nodes) fit({n.x, n.y, n.z}, kNodeFill);
  cam.eye = {cam.target[0] - d * cam.forward[0], cam.target[1] - d * cam.forward[1],
             cam.target[2] - d * cam.forward[2]};
  return cam;
}

void draw_snapshots_3d(const ProblemInstance& instance, const std::vector<Snapshot>& snapshots,
                       const std::string& title, const std::string& png_path, double occupied_above) {
  check_instance(instance);
  if (snapshots.empty()) return;
  const World& world = *instance.world;
  const GridGeometry& g = world.geometry;
  const std::size_t cells = g.size();
  for (const Snapshot& s : snapshots) {
    if (s.probability.size() != cells)
      throw std::logic_error("draw_snapshots_3d: snapshot at step " + std::to_string(s.step) + " has " +
                             std::to_string(s.probability.size()) + " probabilities for " + std::to_string(cells) +
                             " voxels");
    for (int n : s.path)
      if (n < 0 || static_cast<std::size_t>(n) >= instance.nodes.size())
        throw std::logic_error("draw_snapshots_3d: path node " + std::to_string(n) + " out of range");
  }

  const Snapshot3dLayout layout;
  const int pw = layout.panel_width, ph = layout.panel_height;
  const ViewCamera3d cam = snapshot_camera_3d(instance, pw, ph);
  const Raycaster caster(g, cam);

  // Ground truth seen from the camera: the same for every snapshot, only the colours change.
  auto solid = [&](std::uint32_t idx) { return world.cells[idx] != CellState::Free; };
  const VoxelBox object_box = bounds_of(g, [&](std::uint32_t idx) { return world.cells[idx] == CellState::Occupied; });
  const VoxelBox floor_box = bounds_of(g, [&](std::uint32_t idx) { return world.cells[idx] == CellState::Outside; });
  std::vector<PixelHit> truth(caster.size());
  for (std::size_t p = 0; p < caster.size(); ++p) truth[p] = caster.cast(p, object_box, floor_box, solid);
  // Dense object id of each pixel's voxel (-1: floor, background, or an occupied voxel that is no object),
  // looked up in (cell, id) pairs sorted by cell: memory in objects, not in voxels.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> by_cell;
  by_cell.reserve(instance.object_cells.size());
  for (std::size_t id = 0; id < instance.object_cells.size(); ++id)
    by_cell.emplace_back(instance.object_cells[id], static_cast<std::uint32_t>(id));
  std::sort(by_cell.begin(), by_cell.end());
  std::vector<std::int64_t> truth_object(caster.size(), -1);
  for (std::size_t p = 0; p < caster.size(); ++p) {
    if (truth[p].cell == kNone) continue;
    const auto it = std::lower_bound(by_cell.begin(), by_cell.end(), std::make_pair(truth[p].cell, std::uint32_t{0}));
    if (it != by_cell.end() && it->first == truth[p].cell) truth_object[p] = it->second;
  }

  const int W = layout.image_width(snapshots.size()), H = layout.image_height();
  SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, W, H), &cairo_surface_destroy);
  ContextPtr context(cairo_create(surface.get()), &cairo_destroy);
  cairo_t* cr = context.get();
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_source_rgb(cr, 0, 0, 0);
  draw_text(cr, W / 2.0, 22, title, 15, 0.5);
  char buf[128];
  for (int row = 0; row < 2; ++row) {
    cairo_save(cr);
    cairo_translate(cr, layout.left - 9, layout.panel_y(row) + ph / 2.0);
    cairo_rotate(cr, -kPi / 2);
    std::snprintf(buf, sizeof buf, "belief (p > %.2f)", occupied_above);
    draw_text(cr, 0, 0, row == 0 ? std::string(buf) : std::string("coverage"), 13, 0.5);
    cairo_restore(cr);
  }

  std::vector<std::uint32_t> pixels(caster.size());
  std::vector<std::uint8_t> covered(instance.object_cells.size());
  const float threshold = static_cast<float>(occupied_above);
  for (std::size_t s = 0; s < snapshots.size(); ++s) {
    const Snapshot& snap = snapshots[s];
    const int ox = layout.panel_x(s);

    // Belief: the first voxel held occupied, or the floor.
    auto held = [&](std::uint32_t idx) {
      return world.cells[idx] == CellState::Outside || snap.probability[idx] > threshold;
    };
    const VoxelBox held_box = bounds_of(g, [&](std::uint32_t idx) {
      return world.cells[idx] != CellState::Outside && snap.probability[idx] > threshold;
    });
    for (std::size_t p = 0; p < caster.size(); ++p) {
      const PixelHit h = caster.cast(p, held_box, floor_box, held);
      if (h.cell == kNone)
        pixels[p] = kBackground;
      else if (world.cells[h.cell] == CellState::Outside)
        pixels[p] = kFloor;
      else
        pixels[p] = rgb(kBeliefGrey * h.shade, kBeliefGrey * h.shade, kBeliefGrey * h.shade);
    }
    SurfacePtr belief = to_surface(pixels, pw, ph);

    // Coverage: ground-truth objects, green once a node of the path has covered them.
    std::fill(covered.begin(), covered.end(), 0);
    std::size_t covered_count = 0;
    for (int n : snap.path) {
      if (static_cast<std::size_t>(n) >= instance.object_hits.size()) continue;
      for (std::uint32_t id : instance.object_hits[n])
        if (id < covered.size() && !covered[id]) covered[id] = 1, ++covered_count;
    }
    for (std::size_t p = 0; p < caster.size(); ++p) {
      const PixelHit& h = truth[p];
      if (h.cell == kNone) {
        pixels[p] = kBackground;
      } else if (world.cells[h.cell] == CellState::Outside) {
        pixels[p] = kFloor;
      } else {
        const std::int64_t id = truth_object[p];
        if (id >= 0 && covered[static_cast<std::size_t>(id)])
          pixels[p] = rgb(kCovered[0] * h.shade, kCovered[1] * h.shade, kCovered[2] * h.shade);
        else
          pixels[p] = rgb(kUncoveredGrey * h.shade, kUncoveredGrey * h.shade, kUncoveredGrey * h.shade);
      }
    }
    SurfacePtr coverage = to_surface(pixels, pw, ph);

    for (int row = 0; row < 2; ++row) {
      const int oy = layout.panel_y(row);
      cairo_set_source_surface(cr, row == 0 ? belief.get() : coverage.get(), ox, oy);
      cairo_paint(cr);
      // Frame just outside the panel, so that no frame pixel lies inside it.
      cairo_set_source_rgb(cr, 0.55, 0.55, 0.55);
      cairo_set_line_width(cr, 1);
      cairo_rectangle(cr, ox - 0.5, oy - 0.5, pw + 1, ph + 1);
      cairo_stroke(cr);

      // Overlay, clipped to the panel. Only non-grey colours, so the grey voxel shades stay countable.
      cairo_save(cr);
      cairo_rectangle(cr, ox, oy, pw, ph);
      cairo_clip(cr);
      cairo_translate(cr, ox, oy);
      double u, v;
      cairo_set_source_rgba(cr, 0.2, 0.4, 1.0, 0.7);
      for (const Pose& n : instance.nodes)
        if (cam.project(n.x, n.y, n.z, u, v)) {
          cairo_arc(cr, u, v, 1.6, 0, 2 * kPi);
          cairo_fill(cr);
        }
      cairo_set_source_rgb(cr, 0.85, 0.05, 0.05);
      cairo_set_line_width(cr, 1.8);
      cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
      bool open = false;
      for (int n : snap.path) {
        const Pose& q = instance.nodes[n];
        if (!cam.project(q.x, q.y, q.z, u, v)) {
          open = false;
          continue;
        }
        if (open)
          cairo_line_to(cr, u, v);
        else
          cairo_move_to(cr, u, v);
        open = true;
      }
      cairo_stroke(cr);
      const double tick = 0.025 * std::sqrt(dot(sub(cam.eye, cam.target), sub(cam.eye, cam.target)));  // ~10 px
      for (std::size_t i = 0; i < snap.path.size(); ++i) {
        const Pose& q = instance.nodes[snap.path[i]];
        if (!cam.project(q.x, q.y, q.z, u, v)) continue;
        // Viewing direction: a short tick along the optical axis (body x).
        const double ch = std::cos(q.heading), sh = std::sin(q.heading), cp = std::cos(q.pitch), sp = std::sin(q.pitch);
        double u2, v2;
        if (cam.project(q.x + tick * ch * cp, q.y + tick * sh * cp, q.z - tick * sp, u2, v2)) {
          cairo_set_source_rgb(cr, 0.85, 0.05, 0.05);
          cairo_set_line_width(cr, 1.4);
          cairo_move_to(cr, u, v);
          cairo_line_to(cr, u2, v2);
          cairo_stroke(cr);
        }
        const bool current = i + 1 == snap.path.size();
        cairo_set_source_rgb(cr, 0.85, 0.05, 0.05);
        if (i == 0 && !current) {
          cairo_rectangle(cr, u - 3.5, v - 3.5, 7, 7);
          cairo_fill(cr);
        } else {
          cairo_arc(cr, u, v, current ? 4.5 : 2.8, 0, 2 * kPi);
          cairo_fill(cr);
        }
        if (current) {
          cairo_set_source_rgb(cr, 1.0, 0.6, 0.0);
          cairo_set_line_width(cr, 1.6);
          cairo_arc(cr, u, v, 6.5, 0, 2 * kPi);
          cairo_stroke(cr);
        }
      }
      cairo_restore(cr);
    }

    cairo_set_source_rgb(cr, 0, 0, 0);
    draw_text(cr, ox + pw / 2.0, layout.head - 10, "step " + std::to_string(snap.step), 13, 0.5);
    const std::size_t total = instance.object_cells.size();
    std::snprintf(buf, sizeof buf, "covered %zu / %zu object voxels (%.0f%%)", covered_count, total,
                  total ? 100.0 * covered_count / total : 0.0);
    draw_text(cr, ox + pw / 2.0, layout.panel_y(1) + ph + 17, buf, 12, 0.5);
  }
  save_png(surface.get(), png_path);
}

}  // namespace explore
