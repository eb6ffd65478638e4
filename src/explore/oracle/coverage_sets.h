#pragma once
// The nodes a clairvoyant plan from a state may use, shared by the planners (local search, the exact
// search) and the oracle-gap report.
#include <cstdint>
#include <vector>

#include "explore/episode/instance.h"

namespace explore {

/// In index order, the nodes a route from `current` may visit: unvisited, reachable within
/// `budget_left`, and newly covering at least one object given `covered`.
inline std::vector<int> plan_candidates(const ProblemInstance& inst, const std::vector<std::uint8_t>& covered,
                                        const std::vector<std::uint8_t>& visited, int current, double budget_left) {
  std::vector<int> out;
  for (int v = 0; v < static_cast<int>(inst.nodes.size()); ++v) {
    const double dv = inst.distance(current, v);
    if (visited[v] || v == current || dv > budget_left || !reachable(dv)) continue;
    if (newly_covered(inst, covered, v) > 0) out.push_back(v);
  }
  return out;
}

}  // namespace explore
