// Fuzz target: a ROS map_server YAML file. A small valid PGM (map.pgm) lies next to it, so an
// `image: map.pgm` field resolves and the thresholds, origin and negate fields are reached.
#include <cstdint>

#include "explore/error.h"
#include "explore/io/map_import.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // 4 x 3, maxval 255: occupied, free and unknown cells.
  const std::string pgm =
      std::string("P5\n4 3\n255\n") + std::string("\x00\xfe\xcd\x00\xfe\xfe\xfe\xcd\x00\x00\xfe\xfe", 12);
  fuzz::write_file(fuzz::scratch_path("map.pgm"), pgm);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = fuzz::input_file("map.yaml", data, size);
  try {
    explore::load_map_yaml(path);
  } catch (const explore::InputError& e) {
    fuzz::caught(e);
  }
  return 0;
}
