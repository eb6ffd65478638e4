// world.generator: office_desk. A desk with a monitor, keyboard, lamp, books, mugs and
// other clutter, and a chair, on a floor (like the paper's Gazebo office desks). The scene's bounding box
// is centred on the grid.
#include <algorithm>
#include <array>
#include <cmath>

#include "explore/world/generator.h"
#include "explore/world/generators/office_desk.h"
#include "explore/world/generators/param_checks.h"
#include "explore/world/generators/scene3d.h"

namespace explore {
namespace {

using namespace scene3d;
using namespace param_checks;

struct OfficeDeskParams : GeneratorParamsBase<OfficeDeskParams> {
  double desk_width_min = 1.2, desk_width_max = 1.8;            ///< metres along the desk's long side
  double desk_depth_min = 0.6, desk_depth_max = 0.9;            ///< metres, front to back
  double desk_height_min = 0.70, desk_height_max = 0.78;        ///< height of the desk top above the floor
  double monitor_width_min = 0.45, monitor_width_max = 0.70;    ///< screen width
  double monitor_height_min = 0.28, monitor_height_max = 0.42;  ///< screen height
  double dual_monitor_probability = 0.25;            ///< two screens side by side (when the desk is wide enough)
  double lamp_probability = 0.8;                     ///< an articulated desk lamp at a back corner
  double chair_probability = 0.9;                    ///< a chair in front of the desk
  int clutter_min = 3, clutter_max = 10;             ///< small objects on the desk: mugs, books, bottles, ...
  int floor_clutter_min = 0, floor_clutter_max = 2;  ///< bins, PC towers, cartons next to / under the desk
  double offset_max = 0.1;  ///< the scene centre is shifted from the grid centre by up to this (x and y)

  void visit(ParamVisitor& v) override {
    v("desk_width_min", desk_width_min);
    v("desk_width_max", desk_width_max);
    v("desk_depth_min", desk_depth_min);
    v("desk_depth_max", desk_depth_max);
    v("desk_height_min", desk_height_min);
    v("desk_height_max", desk_height_max);
    v("monitor_width_min", monitor_width_min);
    v("monitor_width_max", monitor_width_max);
    v("monitor_height_min", monitor_height_min);
    v("monitor_height_max", monitor_height_max);
    v("dual_monitor_probability", dual_monitor_probability);
    v("lamp_probability", lamp_probability);
    v("chair_probability", chair_probability);
    v("clutter_min", clutter_min);
    v("clutter_max", clutter_max);
    v("floor_clutter_min", floor_clutter_min);
    v("floor_clutter_max", floor_clutter_max);
    v("offset_max", offset_max);
  }

  void validate(const GridGeometry&, const std::string& prefix) const override {
    require_range(desk_width_min, desk_width_max, prefix, "desk_width");
    require(desk_width_min >= 0.6, prefix + "desk_width_min", "must be >= 0.6 (room for a monitor and a chair)");
    require_range(desk_depth_min, desk_depth_max, prefix, "desk_depth");
    require(desk_depth_min >= 0.4, prefix + "desk_depth_min", "must be >= 0.4");
    require_range(desk_height_min, desk_height_max, prefix, "desk_height");
    require(desk_height_min >= 0.6, prefix + "desk_height_min", "must be >= 0.6 (a chair fits under the desk top)");
    require_range(monitor_width_min, monitor_width_max, prefix, "monitor_width");
    require_range(monitor_height_min, monitor_height_max, prefix, "monitor_height");
    require_probability(dual_monitor_probability, prefix + "dual_monitor_probability");
    require_probability(lamp_probability, prefix + "lamp_probability");
    require_probability(chair_probability, prefix + "chair_probability");
    require_counts(clutter_min, clutter_max, 0, 50, prefix, "clutter");
    require_counts(floor_clutter_min, floor_clutter_max, 0, 10, prefix, "floor_clutter");
    require(offset_max >= 0 && std::isfinite(offset_max), prefix + "offset_max", "must be >= 0");
  }

  void draw(World& world, Rng& rng) const override;
};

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
  if (rng.bernoulli(0.4))
    s.cylinder_on(base, std::max(bw, bd), 2 * bh);
  else
    s.box_on(base, bw, bd, bh);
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
    if (round)
      s.cylinder_on(at(x, y, 0), half, post_h);
    else
      s.box_on(at(x, y, 0), half, half, 0.5 * post_h);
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
        if (sx < 0)
          desk.knee_lo = -0.5 * w + inset + pw;
        else
          desk.knee_hi = 0.5 * w - inset - pw;
      } else {
        const double x = sx * (0.5 * w - inset - pt);
        panel(x, pt, half_d);
        if (sx < 0)
          desk.knee_lo = std::max(desk.knee_lo, x + pt);
        else
          desk.knee_hi = std::min(desk.knee_hi, x - pt);
      }
    }
    if (rng.bernoulli(0.7)) {  // modesty panel at the back
      const double mh = rng.uniform(0.3, 0.5), y = 0.5 * d - rng.uniform(0.03, 0.12);
      s.box(at(0.5 * (desk.knee_lo + desk.knee_hi), y, h - 0.5 * t - 0.5 * mh),
            0.5 * (desk.knee_hi - desk.knee_lo) + 0.01, 0.01, 0.5 * mh);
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
        if (round)
          s.cylinder_on(foot, lh, sh - 0.5 * st);
        else
          s.box_on(foot, lh, lh, 0.5 * (sh - 0.5 * st));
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
  if (kind == 0)
    hx = hy = rng.uniform(0.12, 0.17), hz = 0.5 * rng.uniform(0.25, 0.4);
  else if (kind == 1)
    hx = rng.uniform(0.09, 0.11), hy = rng.uniform(0.2, 0.25), hz = 0.5 * rng.uniform(0.38, 0.48);
  else
    hx = rng.uniform(0.15, 0.25), hy = rng.uniform(0.15, 0.25), hz = 0.5 * rng.uniform(0.15, 0.45);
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

Scene build_office_desk(const OfficeDeskParams& p, Rng& rng) {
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

void OfficeDeskParams::draw(World& world, Rng& rng) const {
  Scene scene = build_office_desk(*this, rng);
  place_centred(scene, world.geometry, offset_max, rng, "office_desk");
  rasterise(world, scene);
}

}  // namespace

std::unique_ptr<GeneratorParams> make_office_desk_params() { return std::make_unique<OfficeDeskParams>(); }

namespace scene3d {
Scene office_desk_workstation(Rng& rng) { return build_office_desk(OfficeDeskParams{}, rng); }
}  // namespace scene3d

}  // namespace explore
