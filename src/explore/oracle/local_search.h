#pragma once
// Local search on a clairvoyant plan: moves that raise the plan's coverage within the budget and the
// horizon (oracle/oracle.h runs it on the family's plans).
#include <cstdint>
#include <vector>

#include "explore/episode/instance.h"
#include "explore/oracle/gcb.h"

namespace explore {

/// Improves `plan` (a route from `current` within `budget_left` and `steps_left`, as plan_gcb returns)
/// by best-improvement moves until none raises its gain: insert an unplanned node, or swap a planned
/// node for an unplanned one; when neither raises the gain, a swap that keeps the gain and shortens the
/// route (freeing budget for a later insertion). The route is re-ordered by 2-opt after every move and
/// each move is checked on the route's exact path length, so the result never lowers the gain, never
/// exceeds `budget_left` and never holds more than `steps_left` nodes. At most `max_moves` moves.
OraclePlan improve_plan(const ProblemInstance& instance, const std::vector<std::uint8_t>& covered,
                        const std::vector<std::uint8_t>& visited, int current, double budget_left, int steps_left,
                        OraclePlan plan, int max_moves = 200);

}  // namespace explore
