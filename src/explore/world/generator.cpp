// The generator registry, the generator configuration and the draw-until-non-empty loop. A new generator
// is one file under world/generators/ that defines its make_*_params() plus one line in the table below.
#include "explore/world/generator.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "explore/error.h"
#include "explore/world/generators/scene3d.h"

namespace explore {

// Defined in world/generators/NAME.cpp.
std::unique_ptr<GeneratorParams> make_parallel_lines_params();
std::unique_ptr<GeneratorParams> make_periphery_blocks_params();
std::unique_ptr<GeneratorParams> make_poisson_disks_params();
std::unique_ptr<GeneratorParams> make_block_world_params();
std::unique_ptr<GeneratorParams> make_floor_plan_params();
std::unique_ptr<GeneratorParams> make_office_desk_params();
std::unique_ptr<GeneratorParams> make_ladder_params();
std::unique_ptr<GeneratorParams> make_construction_site_params();
std::unique_ptr<GeneratorParams> make_office_room_params();

const std::vector<GeneratorKind>& generator_kinds() {
  // 3D grids: large enough that views on a ring of radius up to 2 m around the scene stay inside.
  static const std::vector<GeneratorKind> kinds = {
      {"parallel_lines",
       "two parallel segments under a random affine map (concentrated information)",
       2,
       {500, 500, 1, 1.0},
       make_parallel_lines_params},
      {"periphery_blocks",
       "blocks in a band along the border (distributed information)",
       2,
       {500, 500, 1, 1.0},
       make_periphery_blocks_params},
      {"poisson_disks",
       "disks at the points of a spatial Poisson process",
       2,
       {500, 500, 1, 1.0},
       make_poisson_disks_params},
      {"block_world", "rectangles of varied sizes, some rotated", 2, {500, 500, 1, 1.0}, make_block_world_params},
      {"floor_plan",
       "a building: rooms along corridors, doors, furniture, Outside beyond the walls",
       2,
       {900, 900, 1, 0.05},
       make_floor_plan_params,
       true},
      {"office_desk",
       "a desk with a monitor, lamp, clutter and a chair",
       3,
       {120, 120, 60, 0.04},
       make_office_desk_params},
      {"ladder", "one ladder or step ladder of random shape", 3, {120, 120, 65, 0.04}, make_ladder_params},
      {"construction_site",
       "sparse pallets, pipes, barrels, piles and a wall over a wide area",
       3,
       {120, 120, 30, 0.1},
       make_construction_site_params},
      {"office_room",
       "a furnished office: workstations, bookshelves, partitions, cartons hiding each other",
       3,
       {180, 150, 50, 0.05},
       make_office_room_params},
  };
  return kinds;
}

const GeneratorKind& find_generator_kind(const std::string& name, const std::string& field) {
  std::string known;
  for (const GeneratorKind& k : generator_kinds()) {
    if (k.name == name) return k;
    known += (known.empty() ? "" : ", ") + k.name;
  }
  throw InputError(field + ": unknown generator '" + name + "' (known: " + known + ")");
}

const std::vector<std::string>& generator_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const GeneratorKind& k : generator_kinds()) n.push_back(k.name);
    return n;
  }();
  return names;
}

GeneratorConfig::GeneratorConfig() : GeneratorConfig("parallel_lines") {}

GeneratorConfig::GeneratorConfig(const std::string& name)
    : kind_(&find_generator_kind(name)), params_(kind_->make_params()) {
  width = kind_->grid.width, height = kind_->grid.height, depth = kind_->grid.depth;
  resolution = kind_->grid.resolution;
}

GeneratorConfig::GeneratorConfig(const GeneratorConfig& other)
    : width(other.width),
      height(other.height),
      depth(other.depth),
      resolution(other.resolution),
      surface_only(other.surface_only),
      kind_(other.kind_),
      params_(other.params_->clone()) {}

GeneratorConfig& GeneratorConfig::operator=(const GeneratorConfig& other) {
  if (this != &other) *this = GeneratorConfig(other);
  return *this;
}

GeneratorConfig::~GeneratorConfig() = default;

namespace {

/// Finds one parameter by key; the value is read or written through the matching reference.
class KeyFinder : public ParamVisitor {
 public:
  explicit KeyFinder(const std::string& key) : key_(key) {}
  void operator()(const char* key, double& value) override {
    if (key_ == key) as_double = &value;
  }
  void operator()(const char* key, int& value) override {
    if (key_ == key) as_int = &value;
  }
  void operator()(const char* key, std::string&) override {
    if (key_ == key) text = true;
  }
  double* as_double = nullptr;
  int* as_int = nullptr;
  bool text = false;  ///< the key is a text parameter, which set() and get() (numbers) cannot reach

 private:
  const std::string& key_;
};

class KeyLister : public ParamVisitor {
 public:
  void operator()(const char* key, double&) override { keys.emplace_back(key); }
  void operator()(const char* key, int&) override { keys.emplace_back(key); }
  void operator()(const char* key, std::string&) override { keys.emplace_back(key); }
  std::vector<std::string> keys;
};

}  // namespace

void GeneratorConfig::set(const std::string& key, double value) {
  KeyFinder f(key);
  params_->visit(f);
  const std::string field = "world." + name() + "." + key;
  if (f.as_double) {
    *f.as_double = value;
  } else if (f.as_int) {
    if (!(std::fabs(value) < 2e9) || value != std::floor(value)) throw InputError(field + ": must be a whole number");
    *f.as_int = static_cast<int>(value);
  } else {
    throw InputError(field + (f.text ? ": is text, not a number" : ": unknown parameter of " + name()));
  }
}

double GeneratorConfig::get(const std::string& key) const {
  KeyFinder f(key);
  const_cast<GeneratorParams&>(*params_).visit(f);  // visit only hands out references; nothing is written
  if (f.as_double) return *f.as_double;
  if (f.as_int) return *f.as_int;
  throw InputError("world." + name() + "." + key +
                   (f.text ? ": is text, not a number" : ": unknown parameter of " + name()));
}

std::vector<std::string> GeneratorConfig::keys() const {
  KeyLister l;
  const_cast<GeneratorParams&>(*params_).visit(l);
  return std::move(l.keys);
}

namespace {

void require(bool ok, const std::string& field, const std::string& what) {
  if (!ok) throw InputError(field + ": " + what);
}

/// A grid of the config's size, all Free; a 3D grid's lowest layer is the floor (Outside).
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
  if (c.volumetric()) {
    const std::size_t layer = static_cast<std::size_t>(c.width) * c.height;
    std::fill(w.cells.begin(), w.cells.begin() + static_cast<std::ptrdiff_t>(layer), CellState::Outside);
  }
  return w;
}

}  // namespace

void validate(const GeneratorConfig& c, const std::string& prefix) {
  require(c.width > 0 && c.height > 0, prefix + "width/height", "must be positive");
  require(c.resolution > 0 && std::isfinite(c.resolution), prefix + "resolution", "must be positive");
  GridGeometry grid;
  grid.width = c.width, grid.height = c.height, grid.resolution = c.resolution;
  if (c.volumetric()) {
    require(c.depth >= 3, prefix + "depth", "must be at least 3 voxel layers for a 3D generator");
    require(c.width >= 3 && c.height >= 3, prefix + "width/height/depth",
            "a 3D world needs at least 3 voxels along each axis");
    require(static_cast<double>(c.width) * c.height * c.depth <= 60e6, prefix + "width/height/depth",
            "grid above 60 million voxels; use a coarser world.resolution");
    grid.depth = c.depth, grid.dims = 3;
  } else {
    require(c.depth == 1, prefix + "depth", "applies to 3D generators only");
    // The same bound as imported maps (map_import.cpp): 400 M cells, about 5.4 GB per running episode.
    require(static_cast<double>(c.width) * c.height <= 400e6, prefix + "width/height",
            "grid above the supported 400 million cells; use a coarser world.resolution");
  }
  c.params().validate(grid, prefix + c.name() + ".");
}

namespace {

World draw_valid(const GeneratorConfig& config, Rng& rng) {
  World w = empty_world(config);
  config.params().draw(w, rng);
  if (config.volumetric() && config.surface_only) scene3d::keep_surface(w);
  return w;
}

}  // namespace

World draw_world(const GeneratorConfig& config, Rng& rng) {
  validate(config, "world.");
  return draw_valid(config, rng);
}

World generate_world(const GeneratorConfig& config, std::uint64_t seed) {
  validate(config, "world.");
  for (int attempt = 0; attempt < 100; ++attempt) {
    Rng rng(derive_seed(seed, "world", {static_cast<std::uint64_t>(attempt)}));
    World w = draw_valid(config, rng);
    w.source = config.name() + " seed " + std::to_string(seed);
    const std::size_t occupied = w.count(CellState::Occupied);
    if (occupied > 0 && occupied < w.cells.size()) return w;
  }
  throw InputError("world." + config.name() + ": parameters never produce a world with both objects and free space");
}

std::string GeneratorMixture::name() const {
  std::string n;
  for (const auto& g : generators) n += (n.empty() ? "" : "+") + g.name();
  return n;
}

bool GeneratorMixture::buildings() const {
  for (const auto& g : generators)
    if (!g.kind().building) return false;
  return true;
}

GeneratorConfig GeneratorMixture::draw(std::uint64_t seed) const {
  if (single()) return generators.front();
  Rng rng(derive_seed(seed, "mixture"));
  double total = 0;
  for (double w : weights) total += w;
  double u = rng.uniform() * total;
  std::size_t k = 0;
  while (k + 1 < generators.size() && u >= weights[k]) u -= weights[k++];
  GeneratorConfig g = generators[k];
  if (!resolutions.empty()) {
    const double r = resolutions[rng.index(resolutions.size())];
    const double scale = g.resolution / r;  // the same metric extent in cells of r metres
    g.width = std::max(1, static_cast<int>(std::lround(g.width * scale)));
    g.height = std::max(1, static_cast<int>(std::lround(g.height * scale)));
    if (g.volumetric()) g.depth = std::max(1, static_cast<int>(std::lround(g.depth * scale)));
    g.resolution = r;
  }
  return g;
}

void validate(const GeneratorMixture& m, const std::string& prefix) {
  require(!m.generators.empty(), prefix + "generators", "must name at least one generator");
  require(m.weights.size() == m.generators.size(), prefix + "generator_weights",
          "needs one weight per generator (" + std::to_string(m.generators.size()) + ")");
  for (double w : m.weights) require(w > 0 && std::isfinite(w), prefix + "generator_weights", "must be positive");
  for (double r : m.resolutions)
    require(r > 0 && std::isfinite(r), prefix + "resolutions", "must be positive metres per cell");
  for (const auto& g : m.generators) {
    require(g.volumetric() == m.volumetric(), prefix + "generators",
            "mixes 2D and 3D generators (" + m.first().name() + " and " + g.name() + ")");
    validate(g, prefix);
    // Each resolution must give a valid grid too (for example not above the cell limit).
    for (double r : m.resolutions) {
      GeneratorMixture one;
      one.generators = {g};
      one.resolutions = {r};
      try {
        validate(one.draw(0), prefix);
      } catch (const InputError& e) {
        throw InputError(prefix + "resolutions: " + std::to_string(r) + " m with " + g.name() + ": " + e.what());
      }
    }
  }
}

World generate_world(const GeneratorMixture& mixture, std::uint64_t seed) {
  return generate_world(mixture.draw(seed), seed);
}

}  // namespace explore
