#include "explore/eval/eval_checkpoint.h"

#include <cstdio>
#include <filesystem>

#include "explore/core/checked_file.h"
#include "explore/error.h"
#include "explore/core/files.h"

namespace explore {

namespace {
constexpr const char* kKind = "eval-instance";
constexpr std::uint32_t kVersion = 1;
}  // namespace

EvalCheckpoint::EvalCheckpoint(std::string dir, std::string fingerprint)
    : dir_(std::move(dir)), fingerprint_(std::move(fingerprint)) {}

std::string EvalCheckpoint::path(std::size_t unit) const {
  char name[32];
  std::snprintf(name, sizeof name, "instance_%06zu.bin", unit);
  return (std::filesystem::path(dir_) / name).string();
}

std::optional<std::string> EvalCheckpoint::load(std::size_t unit) const { return read(unit, true); }

std::optional<std::string> EvalCheckpoint::read(std::size_t unit, bool report_damage) const {
  if (!active()) return std::nullopt;
  const std::string file = path(unit);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) return std::nullopt;
  std::string payload;
  try {
    payload = read_checked_file(file, kKind, kVersion);
  } catch (const InputError& e) {
    if (report_damage) std::fprintf(stderr, "eval: %s; running that instance again\n", e.what());
    return std::nullopt;
  }
  // The payload is the fingerprint, a newline, then the instance's bytes.
  if (payload.size() <= fingerprint_.size() || payload.compare(0, fingerprint_.size(), fingerprint_) != 0 ||
      payload[fingerprint_.size()] != '\n')
    return std::nullopt;  // made by another configuration, build or model: run again
  return payload.substr(fingerprint_.size() + 1);
}

void EvalCheckpoint::store(std::size_t unit, const std::string& bytes) const {
  if (!active()) return;
  ensure_directory(dir_);
  write_checked_file(path(unit), kKind, kVersion, fingerprint_ + "\n" + bytes);
}

std::size_t EvalCheckpoint::count(std::size_t n) const {
  std::size_t kept = 0;
  for (std::size_t i = 0; i < n; ++i) kept += read(i, false).has_value();
  return kept;
}

void EvalCheckpoint::remove() const {
  if (!active()) return;
  std::error_code ec;
  std::filesystem::remove_all(dir_, ec);
  if (ec) std::fprintf(stderr, "eval: could not remove %s: %s\n", dir_.c_str(), ec.message().c_str());
}

}  // namespace explore
