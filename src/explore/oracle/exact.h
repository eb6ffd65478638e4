#pragma once
// The exact optimum of the oracle's problem on small instances, to measure the oracle against: the
// route from the current node of at most `steps_left` views and length at most `budget_left` that
// newly covers the most objects.
#include <cstdint>
#include <vector>

#include "explore/episode/instance.h"
#include "explore/oracle/gcb.h"

namespace explore {

/// Nodes that may enter an exact search (one bit each in the search's visited sets).
constexpr int kMaxExactCandidates = 64;

struct ExactPlan {
  OraclePlan plan;              ///< the best route found (the optimum when `proven_optimal`)
  bool proven_optimal = false;  ///< false: the time limit ended the search first
  std::size_t expanded = 0;     ///< search states expanded
  double seconds = 0;           ///< wall time of the search
};

/// Depth-first branch and bound over routes (the last node and the visited set are the state):
///  - bound: the coverage so far plus the largest (steps left) marginal gains among the nodes still in
///    reach (shortest-path closure of the distances; coverage is submodular, so no route does better);
///  - dominance: a state reached again with the same visited set and last node at no smaller length is
///    dropped (the same coverage, no more budget);
///  - only nodes that add coverage are visited: with distances that satisfy the triangle inequality
///    (Euclidean and geodesic travel do) a node that adds nothing is never needed as a waypoint.
/// Lengths are summed along the route from 0, as plan_gcb's path lengths are. Throws InputError when
/// more than kMaxExactCandidates nodes are reachable with something to gain. `time_limit_s` ≤ 0: none.
ExactPlan plan_exact(const ProblemInstance& instance, const std::vector<std::uint8_t>& covered,
                     const std::vector<std::uint8_t>& visited, int current, double budget_left, int steps_left,
                     double time_limit_s);

}  // namespace explore
