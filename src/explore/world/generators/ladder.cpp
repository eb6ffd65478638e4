// world.generator: ladder. One ladder-like structure of random shape: dense,
// concentrated information.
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

struct LadderParams : GeneratorParamsBase<LadderParams> {
  double height_min = 1.2, height_max = 2.2;            ///< metres, floor to the top of the ladder
  double width_min = 0.35, width_max = 0.6;             ///< distance between the rails at the feet
  double taper_max = 0.25;                              ///< top width = width · (1 − U(0, taper_max))
  int rungs_min = 4, rungs_max = 10;                    ///< rungs (or steps) of the climbing section
  double tilt_min_deg = 0.0, tilt_max_deg = 20.0;       ///< lean from vertical of a straight ladder
  double a_frame_probability = 0.4;                     ///< a free-standing A-frame step ladder instead
  double spread_min_deg = 8.0, spread_max_deg = 16.0;   ///< each A-frame side's angle from vertical
  double extension_probability = 0.25;                  ///< a straight ladder is a two-section extension ladder
  double flat_step_probability = 0.5;                   ///< flat steps instead of round rungs
  double rail_depth_min = 0.05, rail_depth_max = 0.09;  ///< rail cross-section across the ladder plane
  double offset_max = 0.1;  ///< the ladder centre is shifted from the grid centre by up to this

  void visit(ParamVisitor& v) override {
    v("height_min", height_min);
    v("height_max", height_max);
    v("width_min", width_min);
    v("width_max", width_max);
    v("taper_max", taper_max);
    v("rungs_min", rungs_min);
    v("rungs_max", rungs_max);
    v("tilt_min_deg", tilt_min_deg);
    v("tilt_max_deg", tilt_max_deg);
    v("a_frame_probability", a_frame_probability);
    v("spread_min_deg", spread_min_deg);
    v("spread_max_deg", spread_max_deg);
    v("extension_probability", extension_probability);
    v("flat_step_probability", flat_step_probability);
    v("rail_depth_min", rail_depth_min);
    v("rail_depth_max", rail_depth_max);
    v("offset_max", offset_max);
  }

  void validate(const GridGeometry&, const std::string& prefix) const override {
    require_range(height_min, height_max, prefix, "height");
    require(height_min >= 0.5, prefix + "height_min", "must be >= 0.5");
    require_range(width_min, width_max, prefix, "width");
    require(taper_max >= 0 && taper_max < 0.8, prefix + "taper_max", "must be in [0, 0.8)");
    require_counts(rungs_min, rungs_max, 1, 40, prefix, "rungs");
    require(tilt_min_deg >= 0, prefix + "tilt_min_deg", "must be >= 0");
    require(tilt_max_deg <= 45, prefix + "tilt_max_deg", "must be <= 45");
    require(tilt_min_deg <= tilt_max_deg, prefix + "tilt_min_deg", "must be <= tilt_max_deg");
    require_probability(a_frame_probability, prefix + "a_frame_probability");
    require(spread_min_deg > 0, prefix + "spread_min_deg", "must be positive");
    require(spread_max_deg <= 30, prefix + "spread_max_deg", "must be <= 30");
    require(spread_min_deg <= spread_max_deg, prefix + "spread_min_deg", "must be <= spread_max_deg");
    require_probability(extension_probability, prefix + "extension_probability");
    require_probability(flat_step_probability, prefix + "flat_step_probability");
    require_range(rail_depth_min, rail_depth_max, prefix, "rail_depth");
    require(offset_max >= 0 && std::isfinite(offset_max), prefix + "offset_max", "must be >= 0");
  }

  void draw(World& world, Rng& rng) const override;
};

// ladder. Ladder frame: origin on the floor, x along the rungs, sections lean in the y–z plane.

struct Section {
  V3 bottom;      ///< centre between the rails' feet
  V3 up;          ///< unit direction along the rails (in the y–z plane)
  double length;  ///< along `up`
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
    if (flat)
      sc.box(at(0.5 * (a + b)), 0.5 * norm(b - a) + 0.5 * rw, step_d, step_t);
    else
      sc.rod(a, b, rr);
  }
}

Scene build_ladder(const LadderParams& p, Rng& rng) {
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
    if (rng.bernoulli(0.8)) {                                                                       // spreader bars
      const double sf = front.length * rng.uniform(0.4, 0.55), sb = sf * std::cos(a1) / std::cos(a2);
      for (double sx : {-1.0, 1.0})
        sc.bar(rail_point(front, sx, sf), rail_point(back, sx, sb), 0.008, 0.015, {1, 0, 0});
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

void LadderParams::draw(World& world, Rng& rng) const {
  Scene scene = build_ladder(*this, rng);
  place_centred(scene, world.geometry, offset_max, rng, "ladder");
  rasterise(world, scene);
}

}  // namespace

std::unique_ptr<GeneratorParams> make_ladder_params() { return std::make_unique<LadderParams>(); }

}  // namespace explore
