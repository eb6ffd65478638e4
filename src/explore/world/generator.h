#pragma once
// Seeded generators of synthetic worlds, as plug-ins. A generator is one file under world/generators/
// (its parameters, their checks and its drawing) plus one line in the table of world/generator.cpp.
// The 2D ones are the paper's datasets; their lengths are fractions of the map's shorter side ("_frac")
// so that a generator looks the same at any map size. The 3D ones build a voxel scene whose lowest layer
// is the floor (Outside: rays stop there, it is not an object). docs/CONFIG.md and
// docs/WORLDS3D-GENERATORS.md list every parameter.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "explore/core/param_visitor.h"
#include "explore/core/rng.h"
#include "explore/grid.h"

namespace explore {

/// One generator's parameters and how it draws a world from them.
class GeneratorParams {
 public:
  virtual ~GeneratorParams() = default;
  virtual std::unique_ptr<GeneratorParams> clone() const = 0;
  /// Every parameter, once, in the order of the docs, with its key under world.<generator>. (Config
  /// reading, the resolved config in results.json and GeneratorConfig::set/get are written against it.)
  virtual void visit(ParamVisitor& visitor) = 0;
  /// Throws InputError naming the field (prefix e.g. "world.block_world."); `grid` is the world to draw.
  virtual void validate(const GridGeometry& grid, const std::string& prefix) const = 0;
  /// Draws the objects into `world`, whose cells are all Free (3D: the floor layer Outside); it may also
  /// mark cells Outside (floor_plan: beyond the building). Every random choice comes from `rng`. May
  /// throw InputError when the scene cannot fit the grid.
  virtual void draw(World& world, Rng& rng) const = 0;
};

/// The clone() that every generator's parameter struct needs, written once.
template <class Derived>
class GeneratorParamsBase : public GeneratorParams {
 public:
  std::unique_ptr<GeneratorParams> clone() const override {
    return std::make_unique<Derived>(static_cast<const Derived&>(*this));
  }
};

/// Default grid of a generator: cells along x, y, z and metres per cell.
struct GridDefaults {
  int width = 0, height = 0, depth = 0;
  double resolution = 0.0;
};

/// A registered generator (world/generator.cpp).
struct GeneratorKind {
  std::string name;         ///< the world.generator value, and the key of its parameters (world.NAME.*)
  std::string description;  ///< one line, for messages and docs
  int dims = 2;             ///< 2 or 3
  GridDefaults grid;        ///< the world.width/height/depth/resolution defaults
  std::unique_ptr<GeneratorParams> (*make_params)();  ///< the parameters' defaults
  /// A building a robot explores (floor_plan): with geodesic travel, travel.known defaults to belief,
  /// as on imported maps.
  bool building = false;
};

/// Every generator, in registration order (the 2D ones first).
const std::vector<GeneratorKind>& generator_kinds();
/// The kind named `name`; throws InputError "<field>: unknown generator 'x' (known: ...)".
const GeneratorKind& find_generator_kind(const std::string& name, const std::string& field = "world.generator");
/// The names of generator_kinds(), in the same order.
const std::vector<std::string>& generator_names();

/// A generator, its grid and its parameters. Copies are deep: changing a copy's parameters leaves the
/// original as it was.
class GeneratorConfig {
 public:
  /// parallel_lines, the paper's first 2D dataset, with its defaults.
  GeneratorConfig();
  /// The named generator with its default grid and parameters; throws InputError for an unknown name.
  explicit GeneratorConfig(const std::string& name);
  GeneratorConfig(const GeneratorConfig& other);
  GeneratorConfig& operator=(const GeneratorConfig& other);
  GeneratorConfig(GeneratorConfig&&) noexcept = default;
  GeneratorConfig& operator=(GeneratorConfig&&) noexcept = default;
  ~GeneratorConfig();

  int width = 500;          ///< cells
  int height = 500;         ///< cells
  int depth = 1;            ///< voxel layers (1 for the 2D generators)
  double resolution = 1.0;  ///< metres per cell
  /// 3D only: keep the objects' surface voxels. A solid part's interior voxels (all six face neighbours
  /// Occupied, Outside or beyond the grid) become Free; no ray can reach them, so they could never be
  /// covered, and the paper's worlds are surface models. Config key world.surface_only.
  bool surface_only = true;

  const std::string& name() const { return kind_->name; }
  const GeneratorKind& kind() const { return *kind_; }
  bool volumetric() const { return kind_->dims == 3; }
  GeneratorParams& params() { return *params_; }
  const GeneratorParams& params() const { return *params_; }

  /// Sets or reads one parameter by its key under world.<name> (e.g. "count_min"). An int parameter
  /// takes only whole values. Throws InputError naming world.<name>.<key> for an unknown key.
  void set(const std::string& key, double value);
  double get(const std::string& key) const;
  /// Every parameter key, in visit order.
  std::vector<std::string> keys() const;

 private:
  const GeneratorKind* kind_;
  std::unique_ptr<GeneratorParams> params_;
};

/// Several generators and cell sizes as one distribution of worlds (world.generators, world.resolutions).
/// Each world draws its generator by weight and its resolution uniformly from `resolutions` (its grid
/// keeps the metric size of the generator's grid), with a stream derived from the world's seed, so the
/// draw is a function of that seed alone. One generator and no resolutions: exactly that generator.
struct GeneratorMixture {
  std::vector<GeneratorConfig> generators = {GeneratorConfig()};  ///< at least one, all 2D or all 3D
  std::vector<double> weights = {1.0};                            ///< one per generator, positive
  std::vector<double> resolutions;                                ///< metres per cell; empty: each generator's own

  /// The first generator: its name and dimension stand for the mixture in messages and checks.
  const GeneratorConfig& first() const { return generators.front(); }
  bool volumetric() const { return first().volumetric(); }
  bool single() const { return generators.size() == 1 && resolutions.empty(); }
  /// "floor_plan", or "floor_plan+block_world" for a mixture of generators.
  std::string name() const;
  /// Every generator of the mixture draws buildings (GeneratorKind::building).
  bool buildings() const;
  /// The generator and grid of the world drawn with `seed`.
  GeneratorConfig draw(std::uint64_t seed) const;
};

/// Checks the mixture and each generator; throws InputError naming the field (prefix e.g. "world.").
void validate(const GeneratorMixture& mixture, const std::string& prefix);
/// generate_world(mixture.draw(seed), seed).
World generate_world(const GeneratorMixture& mixture, std::uint64_t seed);

/// Generates one world; the same (config, seed) always gives the same grid. Throws InputError for
/// invalid parameters. A generated world is never empty: if a draw leaves no object cell (e.g. a Poisson
/// draw of zero disks) the generator redraws with a derived seed.
World generate_world(const GeneratorConfig& config, std::uint64_t seed);

/// One draw from `rng`: generate_world without its seeding and without the redraw of a world with no
/// object. Validates first.
World draw_world(const GeneratorConfig& config, Rng& rng);

/// Checks the grid and the parameters; throws InputError naming the field (prefix e.g. "world.").
void validate(const GeneratorConfig& config, const std::string& prefix);

}  // namespace explore
