#include "explore/core/memory.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "explore/error.h"

namespace explore {

std::uint64_t memory_limit_bytes() {
  std::uint64_t limit = 0;
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  std::uint64_t kb = 0;
  std::string unit;
  while (meminfo >> key >> kb >> unit)
    if (key == "MemAvailable:") {
      limit = kb * 1024;
      break;
    }
  if (const char* env = std::getenv("EXPLORE_MEMORY_LIMIT")) {
    char* end = nullptr;
    const unsigned long long v = std::strtoull(env, &end, 10);
    if (end == env || *end != '\0' || v == 0)
      throw InputError(std::string("EXPLORE_MEMORY_LIMIT: '") + env + "' is not a positive number of bytes");
    if (limit == 0 || v < limit) limit = v;
  }
  return limit;
}

void require_memory(double bytes, const std::string& what, const std::string& detail, const std::string& advice) {
  const std::uint64_t limit = memory_limit_bytes();
  if (limit == 0 || bytes <= static_cast<double>(limit)) return;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.1f GB", bytes / 1e9);
  std::string msg = what + " needs about " + buf + " (" + detail + "); ";
  std::snprintf(buf, sizeof buf, "%.1f GB", static_cast<double>(limit) / 1e9);
  throw InputError(msg + buf + " are available (" + advice + ")");
}

}  // namespace explore
