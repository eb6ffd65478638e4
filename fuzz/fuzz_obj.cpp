// Fuzz target: a Wavefront OBJ mesh (Open3D's tinyobj reader behind our checks): the
// fuzzed bytes through load_scene (fuzz_scene.h).
#include <cstdint>

#include "fuzz_scene.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fuzz::scene_file("scene.obj", data, size);
}
