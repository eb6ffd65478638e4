#include "explore/policy/oracle_policy.h"

#include <algorithm>
#include <nlohmann/json.hpp>

namespace explore {

namespace {
nlohmann::json planner_json(const OracleConfig& c) {
  return {{"exponents", c.exponents}, {"local_search", local_search_name(c.local_search)}};
}
}  // namespace

std::string OraclePolicy::about() const {
  return nlohmann::json{{"kind", "clairvoyant"}, {"replan", replan_}, {"planner", planner_json(planner_)}}.dump();
}

std::string OracleArgmaxQPolicy::about() const {
  return nlohmann::json{{"kind", "clairvoyant"},
                        {"what", "argmax of the true Q of the oracle's roll-out"},
                        {"replan", oracle_.replan},
                        {"planner", planner_json(oracle_)}}
      .dump();
}

int OraclePolicy::select(const Episode& ep, const std::vector<int>& feasible, Rng&) {
  const bool plan_valid = !plan_.empty() && std::binary_search(feasible.begin(), feasible.end(), plan_.front());
  if (replan_ || !plan_valid) {
    plan_ = plan_oracle(ep.instance, ep.coverage.covered(), ep.visited, ep.current(), ep.remaining_budget(),
                        ep.config.horizon - ep.step, planner_)
                .route;
  }
  if (plan_.empty()) {
    int nearest = feasible.front();
    for (int a : feasible)
      if (ep.travel_cost(a) < ep.travel_cost(nearest)) nearest = a;
    return nearest;
  }
  const int next = plan_.front();
  plan_.erase(plan_.begin());
  return next;
}

int OracleArgmaxQPolicy::select(const Episode& ep, const std::vector<int>& feasible, Rng&) {
  int best = feasible.front();
  std::size_t best_gain = 0;
  for (std::size_t i = 0; i < feasible.size(); ++i) {
    const std::size_t q = oracle_q_gain(ep.instance, ep.coverage.covered(), ep.visited, ep.current(), ep.config.budget,
                                        ep.cost, ep.config.horizon - ep.step, feasible[i], oracle_);
    if (i == 0 || q > best_gain) best = feasible[i], best_gain = q;
  }
  return best;
}

}  // namespace explore
