#pragma once
// Shared by the libFuzzer targets (fuzz/fuzz_*.cpp, docs/FUZZING.md): a scratch directory per process
// and file writing. Parsers that take a path get the fuzzed bytes through a file that is overwritten
// on every execution. An InputError is the expected answer to bad input; anything else that escapes
// (another exception type, a crash, a sanitizer report, a hang, a huge allocation) is a finding.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <string>

namespace fuzz {

/// /tmp/explore-fuzz-XXXXXX, created once per process and removed at a normal exit. (A plain char array:
/// the exit handler must not outlive the string it reads.)
inline const std::string& scratch_dir() {
  static char pattern[] = "/tmp/explore-fuzz-XXXXXX";
  static const std::string dir = [] {
    if (!mkdtemp(pattern)) {
      std::perror("fuzz: mkdtemp");
      std::abort();
    }
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(pattern, ec);
    });
    return std::string(pattern);
  }();
  return dir;
}

/// scratch_dir()/name.
inline std::string scratch_path(const std::string& name) { return scratch_dir() + "/" + name; }

/// Writes (truncating) `size` bytes to `path`; aborts if it cannot (that is the harness, not the parser).
inline void write_file(const std::string& path, const void* data, std::size_t size) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f || (size > 0 && std::fwrite(data, 1, size, f) != size) || std::fclose(f) != 0) {
    std::perror(("fuzz: cannot write " + path).c_str());
    std::abort();
  }
}
inline void write_file(const std::string& path, const std::string& bytes) {
  write_file(path, bytes.data(), bytes.size());
}

/// Writes the fuzzed bytes to scratch_dir()/name and returns the path.
inline std::string input_file(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::string path = scratch_path(name);
  write_file(path, data, size);
  return path;
}

/// With FUZZ_VERBOSE=1 in the environment, prints the InputError a target caught (to see what a seed or
/// a reproducer gets: `FUZZ_VERBOSE=1 build-fuzz/fuzz_ply fuzz/corpus/ply/*`).
inline void caught(const std::exception& e) {
  static const bool verbose = std::getenv("FUZZ_VERBOSE") != nullptr;
  if (verbose) std::fprintf(stderr, "InputError: %s\n", e.what());
}

}  // namespace fuzz
