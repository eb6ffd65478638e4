// Fuzz target: episodes.jsonl, the per-episode record `explore replay` reads (read_episodes_jsonl).
#include <cstdint>

#include "explore/error.h"
#include "explore/eval/episodes.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = fuzz::input_file("episodes.jsonl", data, size);
  try {
    explore::read_episodes_jsonl(path);
  } catch (const explore::InputError& e) {
    fuzz::caught(e);
  }
  return 0;
}
