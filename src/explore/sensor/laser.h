#pragma once
// Simulated 2D laser.
#include <cstdint>
#include <vector>

#include "explore/sensor/node_view.h"
#include "explore/world/grid.h"
#include "explore/world/node_set.h"

namespace explore {

struct LaserConfig {
  double fov_deg = 90.0;  ///< field of view, centred on the node's heading (degrees, (0, 360])
  int rays = 64;          ///< number of rays, evenly spread: angle_i = heading − fov/2 + fov·(i + ½)/rays
  double range = 50.0;    ///< maximum range in metres
};

/// Throws InputError naming the field (prefix e.g. "sensor.") for a non-positive value.
void validate(const LaserConfig& config, const std::string& prefix);

/// Casts the laser from `pose` into `world` (Amanatides–Woo traversal; a ray stops at its first
/// occupied cell for the measurement, at the border or an Outside cell for everything).
NodeView compute_laser_view(const World& world, const Pose& pose, const LaserConfig& laser);

/// The hit cells of compute_laser_view(world, pose, laser) alone (sorted, unique), with every ray
/// stopped at its first object: what a clairvoyant planner needs of a world, at a fraction of the cost.
std::vector<std::uint32_t> laser_hit_cells(const World& world, const Pose& pose, const LaserConfig& laser);

}  // namespace explore
