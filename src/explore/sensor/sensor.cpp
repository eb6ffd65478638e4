#include "explore/sensor/sensor.h"

#include "explore/error.h"
#include "explore/sensor/recording.h"

namespace explore {

const char* sensor_kind_name(SensorKind kind) { return kind == SensorKind::Laser ? "laser" : "depth_camera"; }

NodeView compute_node_view(const World& world, const Pose& pose, const SensorConfig& sensor) {
  const bool volumetric = world.geometry.volumetric();
  if (volumetric != (sensor.kind == SensorKind::DepthCamera))
    throw InputError(std::string("sensor.type: ") + sensor_kind_name(sensor.kind) + " does not fit the " +
                     (volumetric ? "3D" : "2D") + " world " + world.source + " (use " +
                     (volumetric ? "depth_camera" : "laser") + ")");
  if (pose.frame >= 0) {
    if (!world.recording || pose.frame >= static_cast<int>(world.recording->frames.size()))
      throw InputError(world.source + ": node refers to recorded frame " + std::to_string(pose.frame) +
                       ", which the world does not have");
    return compute_recorded_view(world, pose, world.recording->camera, world.recording->frames[pose.frame].ray_depth);
  }
  if (volumetric) return compute_camera_view(world, pose, sensor.camera);
  return compute_laser_view(world, pose, sensor.laser);
}

std::vector<std::uint32_t> node_hit_cells(const World& world, const Pose& pose, const SensorConfig& sensor) {
  if (sensor.kind == SensorKind::Laser && !world.geometry.volumetric() && pose.frame < 0)
    return laser_hit_cells(world, pose, sensor.laser);
  return compute_node_view(world, pose, sensor).hit_cells;
}

}  // namespace explore
