// Fuzz target: a PCD point cloud (ascii, binary, binary_compressed; Open3D's reader behind our checks): the
// fuzzed bytes through load_scene (fuzz_scene.h).
#include <cstdint>

#include "fuzz_scene.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fuzz::scene_file("scene.pcd", data, size);
}
