#include "explore/experiment/generator_config.h"

#include "explore/core/error.h"

namespace explore {
namespace {

/// Reads each parameter the generator visits from world.<generator>.<key>, keeping its default.
class ConfigParamReader : public ParamVisitor {
 public:
  ConfigParamReader(ConfigTree& tree, std::string prefix) : tree_(tree), prefix_(std::move(prefix)) {}
  void operator()(const char* key, double& value) override { value = tree_.get_double(prefix_ + key, value); }
  void operator()(const char* key, int& value) override { value = tree_.get_int(prefix_ + key, value); }

 private:
  ConfigTree& tree_;
  std::string prefix_;
};

}  // namespace

void read_generator(ConfigTree& t, GeneratorConfig& g) {
  const std::string name = t.get_string("world.generator", g.name());
  try {
    if (name != g.name()) g = GeneratorConfig(name);  // that generator's own grid and parameter defaults
    if (g.volumetric()) g.depth = t.get_int("world.depth", g.depth);
    g.width = t.get_int("world.width", g.width);
    g.height = t.get_int("world.height", g.height);
    g.resolution = t.get_double("world.resolution", g.resolution);
    if (g.volumetric()) g.surface_only = t.get_bool("world.surface_only", g.surface_only);
    ConfigParamReader reader(t, "world." + name + ".");
    g.params().visit(reader);
    validate(g, "world.");
  } catch (const InputError& e) {  // validate()'s messages name the key but not the file
    const std::string message = e.what(), prefix = t.origin() + ": ";
    throw InputError(message.rfind(prefix, 0) == 0 ? message : prefix + message);
  }
}

}  // namespace explore
