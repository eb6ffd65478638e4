#pragma once
// One member of the clairvoyant oracle's family of plans: Generalized Cost-Benefit (Zhang &
// Vorobeychik, AAAI 2016) for submodular coverage under a routing budget and a cardinality (remaining
// steps) limit, with the cost in its ratio raised to an exponent r. The oracle itself (oracle/oracle.h)
// runs several exponents, improves the plans by local search and keeps the best.
#include <cstdint>
#include <vector>

#include "explore/episode/instance.h"

namespace explore {

struct OraclePlan {
  std::vector<int> route;  ///< nodes in visiting order (the current node excluded)
  std::size_t gain = 0;    ///< objects newly covered by the whole route
  double cost = 0.0;       ///< route length from the current node
  /// True when the planner knows that no 2-opt move shortens `route` (its last 2-opt run ended so);
  /// local search then skips checking it. False says nothing.
  bool two_opt_settled = false;
};

/// Plans with GCB: starting from an empty route, repeatedly adds the node with the largest marginal
/// coverage gain / (marginal route cost)^exponent (cheapest insertion into the open path from
/// `current`, improved by 2-opt after each addition), among nodes that keep the route within
/// `budget_left` and `steps_left`; then compares with the best single reachable node and keeps the
/// better. exponent 1 is GCB as published; 0 ranks by gain alone (the budget and the horizon still
/// bound the route), which is what a binding horizon with a loose budget needs. `covered` marks already
/// covered objects, `visited` the nodes already visited. Cost: O(steps · |A| · steps) at worst; each
/// addition's insertions are kept (r ≠ 0) or only the few best candidates priced (r = 0), and 2-opt
/// after an addition tries first the moves that remove one of its two new edges.
OraclePlan plan_gcb(const ProblemInstance& instance, const std::vector<std::uint8_t>& covered,
                    const std::vector<std::uint8_t>& visited, int current, double budget_left, int steps_left,
                    double exponent = 1.0);

}  // namespace explore
