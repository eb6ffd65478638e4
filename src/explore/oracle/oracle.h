#pragma once
// The clairvoyant oracle: the best of a family of plans on the true world. The `oracle` policies, the
// Q labels of training, the hallucinating oracle's roll-outs and Env's oracle_q all plan through here.
#include <cstdint>
#include <string>
#include <vector>

#include "explore/episode/instance.h"
#include "explore/oracle/gcb.h"

namespace explore {

/// Which of the family's plans local search improves (oracle.local_search).
enum class LocalSearch {
  None,  ///< "none": the family's plans as GCB makes them
  Best,  ///< "best": only the plan of highest gain (ties: the earlier exponent)
  Each,  ///< "each": every member's plan, then the best of the improved plans
};

/// Parses "none" / "best" / "each"; false for anything else.
bool parse_local_search(const std::string& name, LocalSearch& out);
const char* local_search_name(LocalSearch mode);

struct OracleConfig {
  /// true: the oracle re-plans from the current state after every step and takes the first node;
  /// false: it follows its plan and re-plans only when the plan is used up. Both are measured in
  /// docs/LEARNING.md. The `oracle` policy re-plans; training labels follow the plan by default
  /// (TrainConfig::oracle), one plan per label.
  bool replan = true;
  /// oracle.exponents: the family, one GCB plan per exponent r of its ratio gain / cost^r (1: GCB as
  /// published; 0: gain alone). r = 1 alone fills a binding horizon with cheap nodes of small gain,
  /// r = 0 alone wastes a binding budget. {1, 0} was chosen on dev (docs/oracle/planner_sweep.md): within
  /// 0.001 of {1, 0.5, 0} on every preset, at two plans instead of three.
  std::vector<double> exponents = {1.0, 0.0};
  /// oracle.local_search: see LocalSearch; "best" was chosen on dev (docs/ORACLE.md).
  LocalSearch local_search = LocalSearch::Best;
};

/// The labels' default oracle: the planner's defaults, following its first plan (train.oracle_replan
/// false).
inline OracleConfig open_loop_oracle() {
  OracleConfig c;
  c.replan = false;
  return c;
}

/// The oracle's plan from a state: one plan_gcb per exponent, local search per `config`, and the plan
/// of highest gain (ties: the earlier exponent, unimproved before improved). Never below any member.
OraclePlan plan_oracle(const ProblemInstance& instance, const std::vector<std::uint8_t>& covered,
                       const std::vector<std::uint8_t>& visited, int current, double budget_left, int steps_left,
                       const OracleConfig& config);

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
/// value an action the same way. Cost: one roll-out (one oracle plan, or one per step when re-planning).
std::size_t oracle_q_gain(const ProblemInstance& instance, std::vector<std::uint8_t> covered,
                          std::vector<std::uint8_t> visited, int current, double budget, double cost, int steps_left,
                          int action, const OracleConfig& config);

}  // namespace explore
