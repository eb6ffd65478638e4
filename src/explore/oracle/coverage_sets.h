#pragma once
// Coverage arithmetic shared by the oracle's planners: what a node newly covers against a covered set.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "explore/episode/instance.h"

namespace explore {

/// Objects node `n` would newly cover given `covered`.
inline std::size_t newly_covered(const ProblemInstance& inst, const std::vector<std::uint8_t>& covered, int n) {
  std::size_t g = 0;
  for (std::uint32_t id : inst.object_hits[n]) g += covered[id] == 0;
  return g;
}

/// Marks node `n`'s objects in `covered`; returns how many were new.
inline std::size_t cover_node(const ProblemInstance& inst, std::vector<std::uint8_t>& covered, int n) {
  std::size_t g = 0;
  for (std::uint32_t id : inst.object_hits[n])
    if (!covered[id]) covered[id] = 1, ++g;
  return g;
}

/// Objects the whole `route` newly covers given `covered` (the plan's F(V) gain).
inline std::size_t route_gain(const ProblemInstance& inst, std::vector<std::uint8_t> covered, const std::vector<int>& route) {
  std::size_t g = 0;
  for (int n : route) g += cover_node(inst, covered, n);
  return g;
}

}  // namespace explore
