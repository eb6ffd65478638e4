#pragma once
// Simulated 2D laser.
#include <cstdint>
#include <vector>

#include "explore/sensor/node_view.h"
#include "explore/sensors.h"
#include "explore/grid.h"
#include "explore/views.h"

namespace explore {

/// Casts the laser from `pose` into `world` (Amanatides–Woo traversal; a ray stops at its first
/// occupied cell for the measurement, at the border or an Outside cell for everything).
NodeView compute_laser_view(const World& world, const Pose& pose, const LaserConfig& laser);

/// The hit cells of compute_laser_view(world, pose, laser) alone (sorted, unique), with every ray
/// stopped at its first object: what a clairvoyant planner needs of a world, at a fraction of the cost.
std::vector<std::uint32_t> laser_hit_cells(const World& world, const Pose& pose, const LaserConfig& laser);

/// The view a real scan taken at `pose` gives, in the cells of `region` (a world whose Occupied cells
/// are ignored: only its geometry and Outside cells count). Each ray's cells run to laser.range, the
/// border or the first Outside cell, as in compute_laser_view; its hit is the cell containing the point
/// 1 µm beyond the returned range, so that a return exactly on a cell face marks the cell behind it.
/// A return beyond where the ray's cells end marks nothing occupied. Throws InputError naming the
/// field ("scan.angles", "scan.ranges") for mismatched lengths or a non-finite angle.
NodeView laser_scan_view(const World& region, const Pose& pose, const LaserScan& scan, const LaserConfig& laser);

}  // namespace explore
