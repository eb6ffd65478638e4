// world.generator: construction_site. Sparse objects (pallets, pipes, barrels, block piles,
// heaps, cable reels, a wall) spread over a wide area without touching each other.
#include <algorithm>
#include <array>
#include <cmath>

#include "explore/world/generator.h"
#include "explore/world/generators/param_checks.h"
#include "explore/world/generators/scene3d.h"

namespace explore {
namespace {

using namespace scene3d;
using namespace param_checks;

struct ConstructionSiteParams : GeneratorParamsBase<ConstructionSiteParams> {
  int objects_min = 8, objects_max = 20;  ///< objects drawn (the wall counts as one); some may not fit
  double wall_probability = 0.7;          ///< one of the objects is a short brick wall
  double margin = 0.5;                    ///< metres from the grid's border to any object
  double spacing = 0.4;                   ///< minimum gap between two objects' footprint circles
  int pallet_stack_max = 4;               ///< pallets per stack in [1, pallet_stack_max]
  double pipe_radius_min = 0.08, pipe_radius_max = 0.3;
  double pipe_length_min = 2.0, pipe_length_max = 4.0;
  double wall_length_min = 1.5, wall_length_max = 3.5;
  double wall_height_min = 1.0, wall_height_max = 2.2;

  void visit(ParamVisitor& v) override {
    v("objects_min", objects_min);
    v("objects_max", objects_max);
    v("wall_probability", wall_probability);
    v("margin", margin);
    v("spacing", spacing);
    v("pallet_stack_max", pallet_stack_max);
    v("pipe_radius_min", pipe_radius_min);
    v("pipe_radius_max", pipe_radius_max);
    v("pipe_length_min", pipe_length_min);
    v("pipe_length_max", pipe_length_max);
    v("wall_length_min", wall_length_min);
    v("wall_length_max", wall_length_max);
    v("wall_height_min", wall_height_min);
    v("wall_height_max", wall_height_max);
  }

  void validate(const GridGeometry&, const std::string& prefix) const override {
    require_counts(objects_min, objects_max, 1, 200, prefix, "objects");
    require_probability(wall_probability, prefix + "wall_probability");
    require(margin >= 0 && std::isfinite(margin), prefix + "margin", "must be >= 0");
    require(spacing >= 0 && std::isfinite(spacing), prefix + "spacing", "must be >= 0");
    require(pallet_stack_max >= 1 && pallet_stack_max <= 10, prefix + "pallet_stack_max", "must be in [1, 10]");
    require_range(pipe_radius_min, pipe_radius_max, prefix, "pipe_radius");
    require_range(pipe_length_min, pipe_length_max, prefix, "pipe_length");
    require_range(wall_length_min, wall_length_max, prefix, "wall_length");
    require_range(wall_height_min, wall_height_max, prefix, "wall_height");
  }

  void draw(World& world, Rng& rng) const override;
};

// construction_site. Each object is built around its own origin on the floor, then placed.

void build_pallets(Scene& s, const ConstructionSiteParams& p, Rng& rng) {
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
    for (int b = 0; b < 5; ++b)
      s.box_on(base * at(0, -0.5 * W + 0.06 + b * (W - 0.12) / 4, 0.122), 0.5 * L, 0.06, 0.011);
    z += 0.144;
  }
  if (rng.bernoulli(0.4))  // load: bags, bricks or a crate
    s.box_on(at(V3{0, 0, z}, rot_z(rng.uniform(-0.1, 0.1))), 0.5 * L - rng.uniform(0.0, 0.1),
             0.5 * W - rng.uniform(0.0, 0.1), 0.5 * rng.uniform(0.3, 0.8));
}

void build_pipes(Scene& s, const ConstructionSiteParams& p, Rng& rng) {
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

void build_wall(Scene& s, const ConstructionSiteParams& p, Rng& rng) {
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

void build_construction_site(World& w, const ConstructionSiteParams& p, Rng& rng, Scene& site) {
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
      case 0:
        build_pallets(obj, p, rng);
        break;
      case 1:
        build_pipes(obj, p, rng);
        break;
      case 2:
        build_barrels(obj, rng);
        break;
      case 3:
        build_block_pile(obj, rng);
        break;
      case 4:
        build_heap(obj, rng);
        break;
      case 5:
        build_cable_reel(obj, rng);
        break;
      default:
        build_wall(obj, p, rng);
        break;
    }
    obj.transform(at(V3{}, rot_z(rng.uniform(-kPi, kPi))));
    Box3 b = obj.bounds();
    obj.transform(at(-0.5 * (b.lo.x + b.hi.x), -0.5 * (b.lo.y + b.hi.y), 0));
    b = obj.bounds();
    const double r = 0.5 * std::hypot(b.hi.x - b.lo.x, b.hi.y - b.lo.y) + res;
    if (b.hi.z > g.extent_z() - 2 * res)
      throw InputError("world.depth: a " + metres(g.extent_z()) +
                       " m tall grid is too low for construction_site objects " + "(one is " + metres(b.hi.z) +
                       " m tall above the floor); enlarge world.depth or lower wall_height_max");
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

void ConstructionSiteParams::draw(World& world, Rng& rng) const {
  Scene scene;
  build_construction_site(world, *this, rng, scene);
  rasterise(world, scene);
}

}  // namespace

std::unique_ptr<GeneratorParams> make_construction_site_params() { return std::make_unique<ConstructionSiteParams>(); }

}  // namespace explore
