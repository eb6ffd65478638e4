// world.generator: block_world. Random rectangles of varied sizes, some axis-aligned and some rotated.
#include "explore/geometry.h"
#include "explore/world/generator.h"
#include "explore/world/generators/param_checks.h"
#include "explore/world/generators/raster2d.h"

namespace explore {
namespace {

using namespace param_checks;
using raster2d::Vec2;

struct BlockWorldParams : GeneratorParamsBase<BlockWorldParams> {
  int count_min = 10, count_max = 25;                 ///< blocks per world
  double size_min_frac = 0.02, size_max_frac = 0.10;  ///< side length of a block
  double rotated_fraction = 0.5;                      ///< probability that a block gets a random rotation

  void visit(ParamVisitor& v) override {
    v("count_min", count_min), v("count_max", count_max);
    v("size_min_frac", size_min_frac), v("size_max_frac", size_max_frac);
    v("rotated_fraction", rotated_fraction);
  }

  void validate(const GridGeometry&, const std::string& prefix) const override {
    require_counts(count_min, count_max, 1, 100000, prefix, "count");
    require_range(size_min_frac, size_max_frac, prefix, "size");
    require_probability(rotated_fraction, prefix + "rotated_fraction");
  }

  void draw(World& w, Rng& rng) const override {
    const double side = raster2d::shorter_side(w.geometry);
    const double ex = w.geometry.extent_x(), ey = w.geometry.extent_y();
    const int count = static_cast<int>(rng.integer(count_min, count_max));
    for (int i = 0; i < count; ++i) {
      const Vec2 c{rng.uniform(0.0, ex), rng.uniform(0.0, ey)};
      const double sx = rng.uniform(size_min_frac, size_max_frac) * side;
      const double sy = rng.uniform(size_min_frac, size_max_frac) * side;
      const double angle = rng.bernoulli(rotated_fraction) ? rng.uniform(0.0, kPi) : 0.0;
      raster2d::fill_convex(w, raster2d::rectangle(c, sx, sy, angle));
    }
  }
};

}  // namespace

std::unique_ptr<GeneratorParams> make_block_world_params() { return std::make_unique<BlockWorldParams>(); }

}  // namespace explore
