#pragma once
// The clairvoyant oracle's planner: Generalized Cost-Benefit (Zhang & Vorobeychik, AAAI 2016) for
// submodular coverage under a routing budget and a cardinality (remaining steps) limit.
#include <cstdint>
#include <vector>

#include "explore/episode/instance.h"

namespace explore {

struct OracleConfig {
  /// true: the oracle re-plans from the current state after every step and takes the first node;
  /// false: it follows its plan and re-plans only when the plan is used up. Both are measured in
  /// docs/LEARNING.md. The `oracle` policy re-plans; training labels follow the plan by default
  /// (TrainConfig::oracle), one GCB plan per label.
  bool replan = true;
};

struct OraclePlan {
  std::vector<int> route;  ///< nodes in visiting order (the current node excluded)
  std::size_t gain = 0;    ///< objects newly covered by the whole route
  double cost = 0.0;       ///< route length from the current node
};

/// Plans with GCB: starting from an empty route, repeatedly adds the node with the largest marginal
/// coverage gain per marginal route cost (cheapest insertion into the open path from `current`,
/// improved by 2-opt after each addition), among nodes that keep the route within `budget_left` and
/// `steps_left`; then compares with the best single reachable node and keeps the better. `covered`
/// marks already covered objects, `visited` the nodes already visited. Cost: O(steps · |A| · steps).
OraclePlan plan_gcb(const ProblemInstance& instance, const std::vector<std::uint8_t>& covered,
                    const std::vector<std::uint8_t>& visited, int current, double budget_left, int steps_left);

/// The roll-out value used for Q labels: objects newly covered when the oracle runs from the given
/// state (path length `cost` so far out of `budget`) for `steps_left` steps, re-planning or following
/// its first plan per `config`. The remaining budget is budget − cost, accumulated exactly as an
/// executed Episode does, so a roll-out and an executed episode see the same feasible sets.
std::size_t oracle_rollout_gain(const ProblemInstance& instance, std::vector<std::uint8_t> covered,
                                std::vector<std::uint8_t> visited, int current, double budget, double cost,
                                int steps_left, const OracleConfig& config);

/// Q^{π_OR}_{T−t+1}(s, φ, a) in object cells (divide by F(V) for the reward scale): what `action` newly
/// covers from state s (the `covered` objects, `visited` nodes, at `current` after path length `cost`,
/// with `steps_left` steps before taking the action), plus what the oracle's roll-out from s ∪ a covers
/// in the steps after it. The training labels and the hallucinating oracle both call it, so that they
/// value an action the same way. Cost: one roll-out (one GCB plan, or one per step when re-planning).
std::size_t oracle_q_gain(const ProblemInstance& instance, std::vector<std::uint8_t> covered,
                          std::vector<std::uint8_t> visited, int current, double budget, double cost, int steps_left,
                          int action, const OracleConfig& config);

}  // namespace explore
