#pragma once
// Reading the 3D generators' parameters from a configuration (the world layer knows no config files).
#include "explore/experiment/config_tree.h"
#include "explore/world/generators3d.h"

namespace explore {

/// Reads world.surface_only, world.office_desk.*, world.ladder.*, world.construction_site.* from the
/// config tree, then validates (errors are prefixed with the config's origin).
void read_generator_3d_params(ConfigTree& tree, Generator3DParams& params);

}  // namespace explore
