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

/// One 2D laser scan as a real sensor reports it (sensor_msgs/LaserScan without the timing): ray i
/// leaves the sensor at `angles[i]` radians counter-clockwise from its heading and returned at
/// `ranges[i]` metres. A range that is not finite, not positive, or not below the sensor's maximum
/// range is a ray without a return: the cells along it up to the maximum range are seen free.
struct LaserScan {
  std::vector<double> angles;
  std::vector<double> ranges;
};

/// Throws InputError naming the field (prefix e.g. "sensor.") for a non-positive value.
void validate(const LaserConfig& config, const std::string& prefix);

/// Casts the laser from `pose` into `world` (Amanatides–Woo traversal; a ray stops at its first
/// occupied cell for the measurement, at the border or an Outside cell for everything).
NodeView compute_laser_view(const World& world, const Pose& pose, const LaserConfig& laser);

/// The hit cells of compute_laser_view(world, pose, laser) alone (sorted, unique), with every ray
/// stopped at its first object: what a clairvoyant planner needs of a world, at a fraction of the cost.
std::vector<std::uint32_t> laser_hit_cells(const World& world, const Pose& pose, const LaserConfig& laser);

/// The scan the simulated laser would report from `pose` in `world`: the rays of compute_laser_view,
/// each with the distance at which it enters its first occupied cell, or +inf (no return) when it
/// reaches the maximum range, the border or an Outside cell first.
LaserScan simulate_laser_scan(const World& world, const Pose& pose, const LaserConfig& laser);

/// The ray angles simulate_laser_scan reports from `pose` (relative to its heading), bit for bit: what a
/// scan of this laser whose angles arrive rounded (sensor_msgs/LaserScan's float32) is integrated with.
std::vector<double> laser_ray_offsets(const Pose& pose, const LaserConfig& laser);

/// The view a real scan taken at `pose` gives, in the cells of `region` (a world whose Occupied cells
/// are ignored: only its geometry and Outside cells count). Each ray's cells run to laser.range, the
/// border or the first Outside cell, as in compute_laser_view; its hit is the cell containing the point
/// 1 µm beyond the returned range, so that a return exactly on a cell face marks the cell behind it.
/// A return beyond where the ray's cells end marks nothing occupied. Throws InputError naming the
/// field ("scan.angles", "scan.ranges") for mismatched lengths or a non-finite angle.
NodeView laser_scan_view(const World& region, const Pose& pose, const LaserScan& scan, const LaserConfig& laser);

}  // namespace explore
