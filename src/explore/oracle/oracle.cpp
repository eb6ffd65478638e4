#include "explore/oracle/oracle.h"

#include "explore/oracle/local_search.h"

namespace explore {

bool parse_local_search(const std::string& name, LocalSearch& out) {
  for (LocalSearch m : {LocalSearch::None, LocalSearch::Best, LocalSearch::Each})
    if (name == local_search_name(m)) return out = m, true;
  return false;
}

const char* local_search_name(LocalSearch mode) {
  switch (mode) {
    case LocalSearch::None:
      return "none";
    case LocalSearch::Best:
      return "best";
    case LocalSearch::Each:
      return "each";
  }
  return "none";
}

OraclePlan plan_oracle(const ProblemInstance& inst, const std::vector<std::uint8_t>& covered,
                       const std::vector<std::uint8_t>& visited, int current, double budget_left, int steps_left,
                       const OracleConfig& config) {
  OraclePlan best;
  bool first = true;
  for (double r : config.exponents) {
    OraclePlan plan = plan_gcb(inst, covered, visited, current, budget_left, steps_left, r);
    if (config.local_search == LocalSearch::Each)
      plan = improve_plan(inst, covered, visited, current, budget_left, steps_left, std::move(plan));
    if (first || plan.gain > best.gain) best = std::move(plan);
    first = false;
  }
  if (config.local_search == LocalSearch::Best)
    best = improve_plan(inst, covered, visited, current, budget_left, steps_left, std::move(best));
  return best;
}

std::size_t oracle_rollout_gain(const ProblemInstance& inst, std::vector<std::uint8_t> covered,
                                std::vector<std::uint8_t> visited, int current, double budget, double cost,
                                int steps_left, const OracleConfig& config) {
  if (!config.replan) return plan_oracle(inst, covered, visited, current, budget - cost, steps_left, config).gain;
  std::size_t total = 0;
  while (steps_left > 0) {
    const OraclePlan plan = plan_oracle(inst, covered, visited, current, budget - cost, steps_left, config);
    if (plan.route.empty()) break;  // nothing left to gain within the budget
    const int next = plan.route.front();
    cost += inst.distance(current, next);
    current = next;
    visited[next] = 1;
    total += cover_node(inst, covered, next);
    --steps_left;
  }
  return total;
}

std::size_t oracle_q_gain(const ProblemInstance& inst, std::vector<std::uint8_t> covered,
                          std::vector<std::uint8_t> visited, int current, double budget, double cost, int steps_left,
                          int action, const OracleConfig& config) {
  std::size_t gain = cover_node(inst, covered, action);
  visited[action] = 1;
  cost += inst.distance(current, action);
  gain +=
      oracle_rollout_gain(inst, std::move(covered), std::move(visited), action, budget, cost, steps_left - 1, config);
  return gain;
}

}  // namespace explore
