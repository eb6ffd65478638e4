// world.tum: real RGB-D recordings in the TUM benchmark format, each a sequence directory
// (io/tum_sequence.h, docs/TUM.md). The nodes are the recorded frames.
#include <algorithm>

#include "explore/error.h"
#include "explore/experiment/world_source.h"
#include "explore/io/tum_sequence.h"

namespace explore {
namespace {

struct TumParams : WorldSourceParams {
  /// world.resolution, world.margin, world.frame_step, ..., and the recording's intrinsics
  /// (world.camera.*); its ray stride and ranges are the run's sensor.camera ones, set at load.
  TumConfig tum;
};

}  // namespace

WorldSourceKind make_tum_source() {
  WorldSourceKind k;
  k.name = "tum";
  k.summary = "RGB-D recordings in the TUM format (sequence directories)";
  k.volumetric = true;
  k.imported = false;  // the frames are where the camera was: straight lines between them
  k.nodes_are_frames = true;
  k.read = [](ConfigTree& t) {
    auto p = std::make_shared<TumParams>();
    auto& tc = p->tum;
    tc.resolution = t.get_double("world.resolution", tc.resolution);
    tc.margin = t.get_double("world.margin", tc.margin);
    tc.frame_step = t.get_int("world.frame_step", tc.frame_step);
    tc.depth_scale = t.get_double("world.depth_scale", tc.depth_scale);
    tc.max_time_difference = t.get_double("world.max_time_difference", tc.max_time_difference);
    tc.max_voxels = static_cast<std::size_t>(t.get_uint64("world.max_voxels", tc.max_voxels));
    tc.interpolate = t.get_bool("world.interpolate", tc.interpolate);
    read_camera_intrinsics(t, "world.camera.", tc.camera);
    validate(tc, "world.");  // stride and ranges are the defaults here; sensor.camera.* replaces them
    return p;
  };
  k.check_sensor = [](const WorldSourceParams& params, const SensorConfig& sensor) {
    const CameraConfig& rec = static_cast<const TumParams&>(params).tum.camera;
    if (sensor.camera.stride > std::max(rec.width, rec.height))
      throw InputError("sensor.camera.stride: must be at most the recording's image size (world.camera.width/height)");
  };
  k.load = [](const WorldSourceParams& params, const std::string& file, const WorldLoadContext& context) {
    TumConfig tc = static_cast<const TumParams&>(params).tum;
    // The recording keeps its own intrinsics and takes the rays and ranges from the run's camera.
    tc.camera.min_range = context.sensor.camera.min_range;
    tc.camera.max_range = context.sensor.camera.max_range;
    tc.camera.stride = context.sensor.camera.stride;
    tc.threads = context.threads;  // fusing a sequence gives the same voxels on any thread count
    return load_tum_sequence(file, tc);
  };
  return k;
}

}  // namespace explore
