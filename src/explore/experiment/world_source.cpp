// The file-source registry. A new source is one file under experiment/world_sources/ that defines its
// make_<name>_source() plus one line in the table below.
#include "explore/experiment/world_source.h"

namespace explore {

// Defined in experiment/world_sources/NAME.cpp.
WorldSourceKind make_maps_source();
WorldSourceKind make_scenes_source();
WorldSourceKind make_tum_source();

const std::vector<WorldSourceKind>& world_source_kinds() {
  static const std::vector<WorldSourceKind> kinds = {make_maps_source(), make_scenes_source(), make_tum_source()};
  return kinds;
}

void read_camera_intrinsics(ConfigTree& t, const std::string& prefix, CameraConfig& cam) {
  cam.width = t.get_int(prefix + "width", cam.width);
  cam.height = t.get_int(prefix + "height", cam.height);
  cam.fx = t.get_double(prefix + "fx", cam.fx);
  cam.fy = t.get_double(prefix + "fy", cam.fy);
  cam.cx = t.get_double(prefix + "cx", cam.cx);
  cam.cy = t.get_double(prefix + "cy", cam.cy);
}

}  // namespace explore
