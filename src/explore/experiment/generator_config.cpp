#include "explore/experiment/generator_config.h"

#include <algorithm>

#include "explore/error.h"
#include "explore/experiment/config_params.h"

namespace explore {
namespace {

/// The grid keys, shared by every generator of a mixture.
void read_grid(ConfigTree& t, GeneratorConfig& g) {
  if (g.volumetric()) g.depth = t.get_int("world.depth", g.depth);
  g.width = t.get_int("world.width", g.width);
  g.height = t.get_int("world.height", g.height);
  g.resolution = t.get_double("world.resolution", g.resolution);
  if (g.volumetric()) g.surface_only = t.get_bool("world.surface_only", g.surface_only);
}

void read_params(ConfigTree& t, GeneratorConfig& g) {
  ConfigParamReader reader(t, "world." + g.name() + ".");  // each parameter the generator visits
  g.params().visit(reader);
}

}  // namespace

void read_generator(ConfigTree& t, GeneratorConfig& g) {
  const std::string name = t.get_string("world.generator", g.name());
  try {
    if (name != g.name()) g = GeneratorConfig(name);  // that generator's own grid and parameter defaults
    read_grid(t, g);
    read_params(t, g);
    validate(g, "world.");
  } catch (const InputError& e) {
    throw with_origin(t, e);
  }
}

void read_generators(ConfigTree& t, GeneratorMixture& m) {
  try {
    if (!t.has("world.generators")) {
      GeneratorConfig g = m.first();
      read_generator(t, g);
      m.generators = {g};
      m.weights = {1.0};
    } else {
      if (t.has("world.generator"))
        throw InputError(t.where("world.generators") +
                         " and world.generator are exclusive: name one generator or a list");
      const std::vector<std::string> names = t.get_strings("world.generators", {});
      if (names.empty()) throw InputError(t.where("world.generators") + " must name at least one generator");
      GeneratorConfig grid(names.front());  // the grid's defaults are the first generator's
      read_grid(t, grid);
      m.generators.clear();
      for (const std::string& name : names) {
        if (std::count(names.begin(), names.end(), name) > 1)
          throw InputError(t.where("world.generators") + " names " + name + " twice");
        GeneratorConfig g(name);
        g.width = grid.width, g.height = grid.height, g.depth = g.volumetric() ? grid.depth : 1;
        g.resolution = grid.resolution, g.surface_only = grid.surface_only;
        read_params(t, g);
        m.generators.push_back(std::move(g));
      }
      m.weights = t.get_doubles("world.generator_weights", std::vector<double>(names.size(), 1.0));
    }
    if (t.has("world.resolutions")) m.resolutions = t.get_doubles("world.resolutions", {});
    validate(m, "world.");
  } catch (const InputError& e) {
    throw with_origin(t, e);
  }
}

}  // namespace explore
