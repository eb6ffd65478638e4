// Fuzz target: results.json as `explore replay` reads it (read_results_config: the JSON, its "config"
// object through ConfigTree and read_experiment, the train section and the unknown-key check).
#include <cstdint>

#include "explore/error.h"
#include "explore/eval/episodes.h"
#include "explore/experiment/standard_policies.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = fuzz::input_file("results.json", data, size);
  try {
    explore::read_results_config(path, explore::standard_policies());
  } catch (const explore::InputError& e) {
    fuzz::caught(e);
  }
  return 0;
}
