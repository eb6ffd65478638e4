#pragma once
// Reading a world generator from a configuration (the world layer knows no config files).
#include "explore/experiment/config_tree.h"
#include "explore/world/generator.h"

namespace explore {

/// Reads world.generator, the grid (world.width/height/resolution, and world.depth and
/// world.surface_only for a 3D generator) and the generator's own parameters world.<generator>.* as its
/// plug-in lists them, then validates. The keys of other generators are not read (so the tree reports
/// them as unknown keys). Errors name the config file and the key.
void read_generator(ConfigTree& tree, GeneratorConfig& generator);

/// Reads world.generator as read_generator does, or world.generators (a list sharing the grid keys,
/// whose defaults are the first one's; each generator's parameters under world.<generator>.*) with
/// world.generator_weights (default: equal), and world.resolutions (optional), then validates.
void read_generators(ConfigTree& tree, GeneratorMixture& mixture);

}  // namespace explore
