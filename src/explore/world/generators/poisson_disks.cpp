// world.generator: poisson_disks. Disks whose centres follow a homogeneous spatial Poisson process.
#include "explore/world/generator.h"
#include "explore/world/generators/param_checks.h"
#include "explore/world/generators/raster2d.h"

namespace explore {
namespace {

using namespace param_checks;
using raster2d::Vec2;

struct PoissonDisksParams : GeneratorParamsBase<PoissonDisksParams> {
  double density = 1.0;  ///< expected number of disk centres per 10,000 m² (100 m × 100 m)
  double radius_min_frac = 0.01, radius_max_frac = 0.03;

  void visit(ParamVisitor& v) override {
    v("density", density);
    v("radius_min_frac", radius_min_frac), v("radius_max_frac", radius_max_frac);
  }

  void validate(const GridGeometry& grid, const std::string& prefix) const override {
    require_positive(density, prefix + "density");
    require(density * grid.extent_x() * grid.extent_y() / 1e4 < 700, prefix + "density",
            "expected disk count must be below 700");
    require_range(radius_min_frac, radius_max_frac, prefix, "radius");
  }

  void draw(World& w, Rng& rng) const override {
    const double side = raster2d::shorter_side(w.geometry);
    const double ex = w.geometry.extent_x(), ey = w.geometry.extent_y();
    const int count = rng.poisson(density * ex * ey / 1e4);
    for (int i = 0; i < count; ++i) {
      const Vec2 c{rng.uniform(0.0, ex), rng.uniform(0.0, ey)};
      raster2d::fill_disk(w, c, rng.uniform(radius_min_frac, radius_max_frac) * side);
    }
  }
};

}  // namespace

std::unique_ptr<GeneratorParams> make_poisson_disks_params() { return std::make_unique<PoissonDisksParams>(); }

}  // namespace explore
