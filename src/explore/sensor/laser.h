#pragma once
// Simulated 2D laser and the per-node ray geometry that stays fixed for a (world, node set) pair.
#include <cstdint>
#include <vector>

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

/// Everything about one node that does not depend on the robot's belief: the cells each ray passes
/// through (up to maximum range, the map border or the first Outside cell, ignoring obstacles, so the
/// belief-side metrics can walk past unknown obstacles), and the true measurement of the world.
struct NodeView {
  std::vector<std::uint32_t> cells;      ///< all rays' cells, concatenated (cell indices)
  std::vector<std::uint32_t> ray_begin;  ///< ray r has cells [ray_begin[r], ray_begin[r+1])
  /// Position (absolute, into `cells`) of the first occupied cell of each ray, or ray_begin[r+1] when the
  /// ray ends without a hit (max range, border, outside region). Cells before it were seen free.
  std::vector<std::uint32_t> ray_hit;
  std::vector<std::uint32_t> free_cells;  ///< unique cells measured free by this node (hit cells excluded)
  std::vector<std::uint32_t> hit_cells;   ///< unique cells measured occupied (the rays' end points)

  std::size_t ray_count() const { return ray_hit.size(); }
  bool ray_has_hit(std::size_t r) const { return ray_hit[r] < ray_begin[r + 1]; }
};

/// Casts the laser from `pose` into `world` (Amanatides–Woo traversal; a ray stops at its first
/// occupied cell for the measurement, at the border or an Outside cell for everything).
NodeView compute_node_view(const World2D& world, const Pose2D& pose, const LaserConfig& laser);

}  // namespace explore
