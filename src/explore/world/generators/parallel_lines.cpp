// world.generator: parallel_lines. A pair of parallel segments under a random affine transform:
// concentrated information (the paper's first 2D dataset).
#include <algorithm>
#include <cmath>

#include "explore/geometry.h"
#include "explore/world/generator.h"
#include "explore/world/generators/param_checks.h"
#include "explore/world/generators/raster2d.h"

namespace explore {
namespace {

using namespace param_checks;
using raster2d::Vec2;

struct ParallelLinesParams : GeneratorParamsBase<ParallelLinesParams> {
  double length_min_frac = 0.3, length_max_frac = 0.6;  ///< segment length before scaling
  double gap_min_frac = 0.04, gap_max_frac = 0.12;      ///< distance between the two segments
  double scale_min = 0.7, scale_max = 1.3;              ///< isotropic scale
  double shear_max = 0.5;                               ///< shear factor drawn in [-shear_max, shear_max]
  double thickness = 1.0;                               ///< line thickness in metres (at least one cell)

  void visit(ParamVisitor& v) override {
    v("length_min_frac", length_min_frac), v("length_max_frac", length_max_frac);
    v("gap_min_frac", gap_min_frac), v("gap_max_frac", gap_max_frac);
    v("scale_min", scale_min), v("scale_max", scale_max);
    v("shear_max", shear_max), v("thickness", thickness);
  }

  void validate(const GridGeometry&, const std::string& prefix) const override {
    require_range(length_min_frac, length_max_frac, prefix, "length");
    require_range(gap_min_frac, gap_max_frac, prefix, "gap");
    require_range(scale_min, scale_max, prefix, "scale");
    require_non_negative(shear_max, prefix + "shear_max");
    require_positive(thickness, prefix + "thickness");
  }

  void draw(World& w, Rng& rng) const override {
    const double side = raster2d::shorter_side(w.geometry);
    const double len = rng.uniform(length_min_frac, length_max_frac) * side;
    const double gap = rng.uniform(gap_min_frac, gap_max_frac) * side;
    const double theta = rng.uniform(0.0, kPi);
    const double scale = rng.uniform(scale_min, scale_max);
    const double shear = rng.uniform(-shear_max, shear_max);
    const Vec2 centre{rng.uniform(0.3, 0.7) * w.geometry.extent_x(), rng.uniform(0.3, 0.7) * w.geometry.extent_y()};
    // Affine map: rotate ∘ shear ∘ scale, then translate to the centre.
    auto map = [&](Vec2 q) {
      const double sx = q.x * scale, sy = q.y * scale;
      const double hx = sx + shear * sy, hy = sy;
      return Vec2{centre.x + std::cos(theta) * hx - std::sin(theta) * hy,
                  centre.y + std::sin(theta) * hx + std::cos(theta) * hy};
    };
    const double half_width = std::max(thickness / 2, w.geometry.resolution * 0.75);
    for (double off : {-gap / 2, gap / 2})
      raster2d::draw_segment(w, map({-len / 2, off}), map({len / 2, off}), half_width);
  }
};

}  // namespace

std::unique_ptr<GeneratorParams> make_parallel_lines_params() { return std::make_unique<ParallelLinesParams>(); }

}  // namespace explore
