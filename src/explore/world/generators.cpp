#include "explore/world/generators.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "explore/core/error.h"
#include "explore/core/geometry.h"
#include "explore/core/rng.h"

namespace explore {
namespace {


struct Vec2 {
  double x, y;
};

World empty_world(const GeneratorConfig& c) {
  World w;
  w.geometry.width = c.width;
  w.geometry.height = c.height;
  w.geometry.resolution = c.resolution;
  if (c.volumetric()) {
    w.geometry.depth = c.depth;
    w.geometry.dims = 3;
  }
  w.cells.assign(w.geometry.size(), CellState::Free);
  return w;
}

/// Marks every cell whose centre lies in the convex polygon (vertices in metric coordinates, any order
/// around the boundary).
void fill_convex(World& w, const std::vector<Vec2>& poly) {
  const auto& g = w.geometry;
  double minx = 1e300, maxx = -1e300, miny = 1e300, maxy = -1e300;
  for (auto p : poly) {
    minx = std::min(minx, p.x), maxx = std::max(maxx, p.x);
    miny = std::min(miny, p.y), maxy = std::max(maxy, p.y);
  }
  const int x0 = std::max(0, static_cast<int>(std::floor(g.to_grid_x(minx))));
  const int x1 = std::min(g.width - 1, static_cast<int>(std::floor(g.to_grid_x(maxx))));
  const int y0 = std::max(0, static_cast<int>(std::floor(g.to_grid_y(miny))));
  const int y1 = std::min(g.height - 1, static_cast<int>(std::floor(g.to_grid_y(maxy))));
  const std::size_t n = poly.size();
  for (int cy = y0; cy <= y1; ++cy)
    for (int cx = x0; cx <= x1; ++cx) {
      const double px = g.cell_center_x(cx), py = g.cell_center_y(cy);
      bool pos = false, neg = false;
      for (std::size_t i = 0; i < n; ++i) {
        const Vec2 a = poly[i], b = poly[(i + 1) % n];
        const double cross = (b.x - a.x) * (py - a.y) - (b.y - a.y) * (px - a.x);
        pos |= cross > 0;
        neg |= cross < 0;
      }
      if (!(pos && neg)) w.cells[g.index(cx, cy)] = CellState::Occupied;
    }
}

/// Marks every cell whose centre is within `half_width` of segment ab.
void draw_segment(World& w, Vec2 a, Vec2 b, double half_width) {
  const auto& g = w.geometry;
  const int x0 = std::max(0, static_cast<int>(std::floor(g.to_grid_x(std::min(a.x, b.x) - half_width))));
  const int x1 = std::min(g.width - 1, static_cast<int>(std::floor(g.to_grid_x(std::max(a.x, b.x) + half_width))));
  const int y0 = std::max(0, static_cast<int>(std::floor(g.to_grid_y(std::min(a.y, b.y) - half_width))));
  const int y1 = std::min(g.height - 1, static_cast<int>(std::floor(g.to_grid_y(std::max(a.y, b.y) + half_width))));
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  for (int cy = y0; cy <= y1; ++cy)
    for (int cx = x0; cx <= x1; ++cx) {
      const double px = g.cell_center_x(cx), py = g.cell_center_y(cy);
      double t = len2 > 0 ? ((px - a.x) * dx + (py - a.y) * dy) / len2 : 0.0;
      t = std::clamp(t, 0.0, 1.0);
      const double ex = a.x + t * dx - px, ey = a.y + t * dy - py;
      if (ex * ex + ey * ey <= half_width * half_width) w.cells[g.index(cx, cy)] = CellState::Occupied;
    }
}

std::vector<Vec2> rectangle(Vec2 centre, double sx, double sy, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  std::vector<Vec2> out;
  for (auto [u, v] : std::array<std::array<double, 2>, 4>{{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}}) {
    const double lx = u * sx / 2, ly = v * sy / 2;
    out.push_back({centre.x + c * lx - s * ly, centre.y + s * lx + c * ly});
  }
  return out;
}

void gen_parallel_lines(World& w, const ParallelLinesConfig& p, double side, Rng& rng) {
  const double len = rng.uniform(p.length_min_frac, p.length_max_frac) * side;
  const double gap = rng.uniform(p.gap_min_frac, p.gap_max_frac) * side;
  const double theta = rng.uniform(0.0, kPi);
  const double scale = rng.uniform(p.scale_min, p.scale_max);
  const double shear = rng.uniform(-p.shear_max, p.shear_max);
  const Vec2 centre{rng.uniform(0.3, 0.7) * w.geometry.extent_x(), rng.uniform(0.3, 0.7) * w.geometry.extent_y()};
  // Affine map: rotate ∘ shear ∘ scale, then translate to the centre.
  auto map = [&](Vec2 q) {
    const double sx = q.x * scale, sy = q.y * scale;
    const double hx = sx + shear * sy, hy = sy;
    return Vec2{centre.x + std::cos(theta) * hx - std::sin(theta) * hy,
                centre.y + std::sin(theta) * hx + std::cos(theta) * hy};
  };
  const double half_width = std::max(p.thickness / 2, w.geometry.resolution * 0.75);
  for (double off : {-gap / 2, gap / 2}) draw_segment(w, map({-len / 2, off}), map({len / 2, off}), half_width);
}

void gen_periphery_blocks(World& w, const PeripheryBlocksConfig& p, double side, Rng& rng) {
  const double ex = w.geometry.extent_x(), ey = w.geometry.extent_y(), band = p.band_frac * side;
  const int count = static_cast<int>(rng.integer(p.count_min, p.count_max));
  for (int i = 0; i < count; ++i) {
    // Pick one of the four border bands in proportion to its length, then a point within it.
    const double perimeter = 2 * (ex + ey);
    const double s = rng.uniform(0.0, perimeter), depth = rng.uniform(0.0, band);
    Vec2 c;
    if (s < ex) c = {s, depth};
    else if (s < 2 * ex) c = {s - ex, ey - depth};
    else if (s < 2 * ex + ey) c = {depth, s - 2 * ex};
    else c = {ex - depth, s - 2 * ex - ey};
    const double sx = rng.uniform(p.size_min_frac, p.size_max_frac) * side;
    const double sy = rng.uniform(p.size_min_frac, p.size_max_frac) * side;
    fill_convex(w, rectangle(c, sx, sy, 0.0));
  }
}

void gen_poisson_disks(World& w, const PoissonDisksConfig& p, double side, Rng& rng) {
  const double ex = w.geometry.extent_x(), ey = w.geometry.extent_y();
  const int count = rng.poisson(p.density * ex * ey / 1e4);
  const auto& g = w.geometry;
  for (int i = 0; i < count; ++i) {
    const Vec2 c{rng.uniform(0.0, ex), rng.uniform(0.0, ey)};
    const double r = rng.uniform(p.radius_min_frac, p.radius_max_frac) * side;
    const int x0 = std::max(0, static_cast<int>(std::floor(g.to_grid_x(c.x - r))));
    const int x1 = std::min(g.width - 1, static_cast<int>(std::floor(g.to_grid_x(c.x + r))));
    const int y0 = std::max(0, static_cast<int>(std::floor(g.to_grid_y(c.y - r))));
    const int y1 = std::min(g.height - 1, static_cast<int>(std::floor(g.to_grid_y(c.y + r))));
    for (int cy = y0; cy <= y1; ++cy)
      for (int cx = x0; cx <= x1; ++cx) {
        const double dx = g.cell_center_x(cx) - c.x, dy = g.cell_center_y(cy) - c.y;
        if (dx * dx + dy * dy <= r * r) w.cells[g.index(cx, cy)] = CellState::Occupied;
      }
  }
}

void gen_block_world(World& w, const BlockWorldConfig& p, double side, Rng& rng) {
  const double ex = w.geometry.extent_x(), ey = w.geometry.extent_y();
  const int count = static_cast<int>(rng.integer(p.count_min, p.count_max));
  for (int i = 0; i < count; ++i) {
    const Vec2 c{rng.uniform(0.0, ex), rng.uniform(0.0, ey)};
    const double sx = rng.uniform(p.size_min_frac, p.size_max_frac) * side;
    const double sy = rng.uniform(p.size_min_frac, p.size_max_frac) * side;
    const double angle = rng.bernoulli(p.rotated_fraction) ? rng.uniform(0.0, kPi) : 0.0;
    fill_convex(w, rectangle(c, sx, sy, angle));
  }
}

void require(bool ok, const std::string& field, const std::string& what) {
  if (!ok) throw InputError(field + ": " + what);
}

void require_range(double lo, double hi, const std::string& prefix, const std::string& name) {
  require(lo > 0 && hi >= lo, prefix + name + "_min/_max", "need 0 < min <= max");
}

}  // namespace

const std::vector<std::string>& generator_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n = {"parallel_lines", "periphery_blocks", "poisson_disks", "block_world"};
    for (const auto& name : generator_3d_names()) n.push_back(name);
    return n;
  }();
  return names;
}

void validate(const GeneratorConfig& c, const std::string& prefix) {
  const auto& names = generator_names();
  if (std::find(names.begin(), names.end(), c.name) == names.end()) {
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    throw InputError(prefix + "generator: unknown generator '" + c.name + "' (known: " + list + ")");
  }
  require(c.width > 0 && c.height > 0, prefix + "width/height", "must be positive");
  require(c.resolution > 0 && std::isfinite(c.resolution), prefix + "resolution", "must be positive");
  if (c.volumetric()) {
    require(c.depth >= 3, prefix + "depth", "must be at least 3 voxel layers for a 3D generator");
    require(static_cast<double>(c.width) * c.height * c.depth <= 60e6, prefix + "width/height/depth",
            "grid above 60 million voxels; use a coarser world.resolution");
    validate(c.params_3d, prefix);
    return;
  }
  require(c.depth == 1, prefix + "depth", "applies to 3D generators only");
  // The same bound as imported maps (map_import.cpp): 400 M cells, about 5.4 GB per running episode.
  require(static_cast<double>(c.width) * c.height <= 400e6, prefix + "width/height",
          "grid above the supported 400 million cells; use a coarser world.resolution");
  const auto& pl = c.parallel_lines;
  const std::string pp = prefix + "parallel_lines.";
  require_range(pl.length_min_frac, pl.length_max_frac, pp, "length");
  require_range(pl.gap_min_frac, pl.gap_max_frac, pp, "gap");
  require_range(pl.scale_min, pl.scale_max, pp, "scale");
  require(pl.shear_max >= 0, pp + "shear_max", "must be >= 0");
  require(pl.thickness > 0, pp + "thickness", "must be positive");
  const auto& pb = c.periphery_blocks;
  const std::string bp = prefix + "periphery_blocks.";
  require(pb.count_min >= 1 && pb.count_max >= pb.count_min, bp + "count_min/count_max", "need 1 <= min <= max");
  require_range(pb.size_min_frac, pb.size_max_frac, bp, "size");
  require(pb.band_frac > 0 && pb.band_frac <= 0.5, bp + "band_frac", "must be in (0, 0.5]");
  const auto& pd = c.poisson_disks;
  const std::string dp = prefix + "poisson_disks.";
  require(pd.density > 0, dp + "density", "must be positive");
  // Size-dependent, so only for the generator in use (a large periphery_blocks world is fine).
  if (c.name == "poisson_disks")
    require(pd.density * c.width * c.resolution * c.height * c.resolution / 1e4 < 700, dp + "density",
            "expected disk count must be below 700");
  require_range(pd.radius_min_frac, pd.radius_max_frac, dp, "radius");
  const auto& bw = c.block_world;
  const std::string wp = prefix + "block_world.";
  require(bw.count_min >= 1 && bw.count_max >= bw.count_min, wp + "count_min/count_max", "need 1 <= min <= max");
  require_range(bw.size_min_frac, bw.size_max_frac, wp, "size");
  require(bw.rotated_fraction >= 0 && bw.rotated_fraction <= 1, wp + "rotated_fraction", "must be in [0, 1]");
}

World generate_world(const GeneratorConfig& config, std::uint64_t seed) {
  validate(config, "world.");
  const double side = std::min(config.width, config.height) * config.resolution;
  for (int attempt = 0; attempt < 100; ++attempt) {
    Rng rng(derive_seed(seed, "world", {static_cast<std::uint64_t>(attempt)}));
    World w = empty_world(config);
    if (config.volumetric()) generate_world_3d(config.name, config.params_3d, w, rng);
    else if (config.name == "parallel_lines") gen_parallel_lines(w, config.parallel_lines, side, rng);
    else if (config.name == "periphery_blocks") gen_periphery_blocks(w, config.periphery_blocks, side, rng);
    else if (config.name == "poisson_disks") gen_poisson_disks(w, config.poisson_disks, side, rng);
    else gen_block_world(w, config.block_world, side, rng);
    w.source = config.name + " seed " + std::to_string(seed);
    const std::size_t occupied = w.count(CellState::Occupied);
    if (occupied > 0 && occupied < w.cells.size()) return w;
  }
  throw InputError("world." + config.name + ": parameters never produce a world with both objects and free space");
}

}  // namespace explore
