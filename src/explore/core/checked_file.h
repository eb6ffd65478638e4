#pragma once
// A small container for the binary files the tool writes (models, data sets): a header with a magic
// string, the file kind, a format version, the payload size and an FNV-1a 64 checksum of the payload.
// Reading checks all of them, so a file from another version, a truncated file or a corrupted file
// gives a clear error instead of garbage.
#include <cstdint>
#include <string>

namespace explore {

std::uint64_t fnv1a64(const std::string& bytes);

/// Writes `payload` atomically (temp file + rename) inside the container.
void write_checked_file(const std::string& path, const std::string& kind, std::uint32_t version,
                        const std::string& payload);

/// Reads and verifies a container written by write_checked_file; throws InputError naming the file and
/// the problem (not an explore file, wrong kind, other format version, truncated, checksum mismatch).
std::string read_checked_file(const std::string& path, const std::string& kind, std::uint32_t version);
/// The same for a reader of several format versions: accepts min_version … max_version and stores the
/// file's in `version`.
std::string read_checked_file(const std::string& path, const std::string& kind, std::uint32_t min_version,
                              std::uint32_t max_version, std::uint32_t& version);

}  // namespace explore
