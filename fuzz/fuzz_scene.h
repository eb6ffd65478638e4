#pragma once
// The body of the scene-file targets (fuzz_ply, fuzz_obj, fuzz_pcd, fuzz_octomap_bt, fuzz_octomap_ot):
// the fuzzed bytes as a file with the format's extension, loaded and voxelised by load_scene.
// max_voxels is small, so fuzzed extents are refused, not allocated. The up direction varies with the
// input length (+z, auto, a vector) to reach the rotations and the plane fit.
#include <cstdint>
#include <string>

#include "explore/error.h"
#include "explore/io/scene_import.h"
#include "fuzz_util.h"

namespace fuzz {

inline int scene_file(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::string path = input_file(name, data, size);
  explore::SceneImportConfig config;
  config.resolution = 0.05;
  config.margin = 0.1;
  config.max_voxels = 200000;
  static const char* ups[] = {"+z", "auto", "0.3 -1 0.2"};
  config.up = ups[size % 3];
  try {
    explore::load_scene(path, config);
  } catch (const explore::InputError& e) {
    caught(e);
  }
  return 0;
}

}  // namespace fuzz
