// Fuzz target: an STL mesh (ASCII or binary; read through Open3D's reader) through load_scene
// (fuzz_scene.h).
#include <cstdint>

#include "fuzz_scene.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fuzz::scene_file("scene.stl", data, size);
}
