// Fuzz target: the training files read back on resume and by analysis tools: the per-iteration
// checkpoints (data/iter_NNN.bin) and the aggregated data set (dataset.bin). A fuzzer cannot fix the
// container's checksum, so the first byte picks the format (bit 0) and the mode (bit 1): the rest is
// either the file as is, or the payload wrapped in a valid container of that format's kind and version
// (read from a reference file the format's own writer produced, so a version bump needs no change here).
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "explore/core/checked_file.h"
#include "explore/error.h"
#include "explore/learn/trainer.h"
#include "fuzz_util.h"

namespace {

struct Format {
  const char* name;
  void (*load)(const std::string& path);
  void (*save_reference)(const std::string& path);
};

// The formats under test. Until the iteration checkpoint existed, only the data set was here; adding
// or switching a format is one line.
const Format kFormats[] = {
    {"dataset", [](const std::string& p) { (void)explore::load_dataset(p); },
     [](const std::string& p) { explore::save_dataset({explore::DataPoint{}}, p); }},
    {"checkpoint", [](const std::string& p) { (void)explore::load_iteration_checkpoint(p); },
     [](const std::string& p) { explore::save_iteration_checkpoint(explore::IterationCheckpoint{}, p); }},
};
constexpr std::size_t kFormatCount = sizeof kFormats / sizeof kFormats[0];

struct Container {
  std::string kind;
  std::uint32_t version = 0;
};
Container containers[kFormatCount];

std::uint32_t u32_at(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(static_cast<unsigned char>(s.at(at + i))) << (8 * i);
  return v;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // Container header (core/checked_file.cpp): 8-byte magic, u32 kind length, kind, u32 version, ...
  for (std::size_t f = 0; f < kFormatCount; ++f) {
    const std::string path = fuzz::scratch_path(std::string("reference_") + kFormats[f].name);
    kFormats[f].save_reference(path);
    std::FILE* in = std::fopen(path.c_str(), "rb");
    std::string bytes(256, '\0');
    bytes.resize(std::fread(&bytes[0], 1, bytes.size(), in));
    std::fclose(in);
    const std::uint32_t kind_len = u32_at(bytes, 8);
    containers[f].kind = bytes.substr(12, kind_len);
    containers[f].version = u32_at(bytes, 12 + kind_len);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::size_t f = (data[0] & 1) % kFormatCount;
  const bool wrapped = (data[0] & 2) != 0;
  const std::string rest(reinterpret_cast<const char*>(data) + 1, size - 1);
  const std::string path = fuzz::scratch_path("checkpoint.bin");
  if (wrapped)
    explore::write_checked_file(path, containers[f].kind, containers[f].version, rest);
  else
    fuzz::write_file(path, rest);
  try {
    kFormats[f].load(path);
  } catch (const explore::InputError& e) {
    fuzz::caught(e);
  }
  return 0;
}
