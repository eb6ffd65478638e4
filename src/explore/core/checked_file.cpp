#include "explore/core/checked_file.h"

#include <fstream>
#include <sstream>

#include "explore/error.h"
#include "explore/core/files.h"

namespace explore {
namespace {
const std::string kMagic = "EXPLORE\x1a";

void put_u32(std::string& s, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) s.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}
void put_u64(std::string& s, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) s.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}
std::uint64_t get_le(const std::string& s, std::size_t at, int bytes) {
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v |= static_cast<std::uint64_t>(static_cast<unsigned char>(s[at + i])) << (8 * i);
  return v;
}
}  // namespace

std::uint64_t fnv1a64(const std::string& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : bytes) h = (h ^ c) * 0x100000001b3ull;
  return h;
}

void write_checked_file(const std::string& path, const std::string& kind, std::uint32_t version,
                        const std::string& payload) {
  std::string out = kMagic;
  put_u32(out, static_cast<std::uint32_t>(kind.size()));
  out += kind;
  put_u32(out, version);
  put_u64(out, payload.size());
  put_u64(out, fnv1a64(payload));
  out += payload;
  write_file_atomic(path, out);
}

std::string read_checked_file(const std::string& path, const std::string& kind, std::uint32_t version) {
  std::uint32_t read = 0;
  return read_checked_file(path, kind, version, version, read);
}

std::string read_checked_file(const std::string& path, const std::string& kind, std::uint32_t min_version,
                              std::uint32_t max_version, std::uint32_t& version) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open " + kind + " file");
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string s = ss.str();
  if (s.size() < kMagic.size() + 4 || s.compare(0, kMagic.size(), kMagic) != 0)
    throw InputError(path + ": not an explore " + kind + " file");
  std::size_t at = kMagic.size();
  const auto kind_len = static_cast<std::size_t>(get_le(s, at, 4));
  at += 4;
  if (kind_len > 64 || s.size() < at + kind_len + 20) throw InputError(path + ": truncated " + kind + " file header");
  const std::string file_kind = s.substr(at, kind_len);
  at += kind_len;
  if (file_kind != kind) throw InputError(path + ": is a '" + file_kind + "' file, expected a '" + kind + "' file");
  const auto file_version = static_cast<std::uint32_t>(get_le(s, at, 4));
  at += 4;
  if (file_version < min_version || file_version > max_version)
    throw InputError(path + ": " + kind + " file format version " + std::to_string(file_version) +
                     ", this build reads version " + std::to_string(min_version) +
                     (max_version > min_version ? " to " + std::to_string(max_version) : std::string()));
  version = file_version;
  const std::uint64_t size = get_le(s, at, 8), checksum = get_le(s, at + 8, 8);
  at += 16;
  if (s.size() - at != size)
    throw InputError(path + ": truncated or padded " + kind + " file (payload " + std::to_string(s.size() - at) +
                     " bytes, header says " + std::to_string(size) + ")");
  std::string payload = s.substr(at);
  if (fnv1a64(payload) != checksum) throw InputError(path + ": corrupted " + kind + " file (checksum mismatch)");
  return payload;
}

}  // namespace explore
