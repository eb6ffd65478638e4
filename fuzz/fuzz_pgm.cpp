// Fuzz target: a bare PGM map (P5 / P2), as world.maps reads it with world.resolution.
#include <cstdint>

#include "explore/error.h"
#include "explore/io/map_import.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = fuzz::input_file("map.pgm", data, size);
  try {
    explore::load_pgm_map(path, 0.05);
  } catch (const explore::InputError& e) {
    fuzz::caught(e);
  }
  return 0;
}
