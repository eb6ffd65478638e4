#pragma once
// The one place where the sensor depends on the dimension: a 2D world is seen by the laser, a 3D world
// by the depth camera, and a recorded sequence by its own depth frames.
#include <string>

#include "explore/sensor/camera.h"
#include "explore/sensor/laser.h"
#include "explore/sensors.h"

namespace explore {

/// The view of node `pose`: laser or camera ray casting, or, for a node that is a recorded frame
/// (pose.frame >= 0), the recorded depth measured at that frame. Throws InputError if the sensor does
/// not fit the world (a laser in a 3D world, a camera in a 2D one).
NodeView compute_node_view(const World& world, const Pose& pose, const SensorConfig& sensor);

/// compute_node_view(world, pose, sensor).hit_cells, computed without the rest of the view where the
/// sensor allows it (the laser stops each ray at its first object).
std::vector<std::uint32_t> node_hit_cells(const World& world, const Pose& pose, const SensorConfig& sensor);

}  // namespace explore
