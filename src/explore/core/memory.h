#pragma once
// A memory check before the big allocations: a run whose grids would not fit is refused with a message
// that says what it needs and what to change, instead of being killed by the kernel part way through.
#include <cstdint>
#include <string>

namespace explore {

/// Bytes the run may use: MemAvailable from /proc/meminfo, capped by the environment variable
/// EXPLORE_MEMORY_LIMIT (bytes; for shared machines and job schedulers). 0 when neither is known.
std::uint64_t memory_limit_bytes();

/// Throws InputError "<what> needs about X GB (<detail>); Y GB are available (<advice>)" when `bytes`
/// exceeds memory_limit_bytes(). Does nothing when the limit is unknown.
void require_memory(double bytes, const std::string& what, const std::string& detail, const std::string& advice);

/// Bytes per grid cell of one running episode: the belief (log-odds 4, cached probability and entropy
/// 8, proximity weight 1) and the instance builder's dense object ids (4). Measured: 13.4 bytes per
/// cell per thread on a 10,000 x 10,000 map (docs/ROBUSTNESS.md).
constexpr double kEpisodeBytesPerCell = 17.0;

}  // namespace explore
