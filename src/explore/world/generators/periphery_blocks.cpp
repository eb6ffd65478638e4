// world.generator: periphery_blocks. Rectangular blocks placed at random in a band along the map border:
// distributed information (the paper's second 2D dataset).
#include "explore/world/generator.h"
#include "explore/world/generators/param_checks.h"
#include "explore/world/generators/raster2d.h"

namespace explore {
namespace {

using namespace param_checks;
using raster2d::Vec2;

struct PeripheryBlocksParams : GeneratorParamsBase<PeripheryBlocksParams> {
  int count_min = 6, count_max = 12;                  ///< blocks per world
  double size_min_frac = 0.03, size_max_frac = 0.10;  ///< side length of a block
  double band_frac = 0.2;                             ///< block centres lie within this distance of the border

  void visit(ParamVisitor& v) override {
    v("count_min", count_min), v("count_max", count_max);
    v("size_min_frac", size_min_frac), v("size_max_frac", size_max_frac);
    v("band_frac", band_frac);
  }

  void validate(const GridGeometry&, const std::string& prefix) const override {
    require_counts(count_min, count_max, 1, 100000, prefix, "count");
    require_range(size_min_frac, size_max_frac, prefix, "size");
    require(band_frac > 0 && band_frac <= 0.5, prefix + "band_frac", "must be in (0, 0.5]");
  }

  void draw(World& w, Rng& rng) const override {
    const double side = raster2d::shorter_side(w.geometry);
    const double ex = w.geometry.extent_x(), ey = w.geometry.extent_y(), band = band_frac * side;
    const int count = static_cast<int>(rng.integer(count_min, count_max));
    for (int i = 0; i < count; ++i) {
      // Pick one of the four border bands in proportion to its length, then a point within it.
      const double perimeter = 2 * (ex + ey);
      const double s = rng.uniform(0.0, perimeter), depth = rng.uniform(0.0, band);
      Vec2 c;
      if (s < ex)
        c = {s, depth};
      else if (s < 2 * ex)
        c = {s - ex, ey - depth};
      else if (s < 2 * ex + ey)
        c = {depth, s - 2 * ex};
      else
        c = {ex - depth, s - 2 * ex - ey};
      const double sx = rng.uniform(size_min_frac, size_max_frac) * side;
      const double sy = rng.uniform(size_min_frac, size_max_frac) * side;
      raster2d::fill_convex(w, raster2d::rectangle(c, sx, sy, 0.0));
    }
  }
};

}  // namespace

std::unique_ptr<GeneratorParams> make_periphery_blocks_params() { return std::make_unique<PeripheryBlocksParams>(); }

}  // namespace explore
