#include "explore/policy/oracle_policy.h"

#include <algorithm>

namespace explore {

int OraclePolicy::select(const Episode& ep, const std::vector<int>& feasible, Rng&) {
  const bool plan_valid = !plan_.empty() && std::binary_search(feasible.begin(), feasible.end(), plan_.front());
  if (replan_ || !plan_valid) {
    plan_ = plan_gcb(ep.instance, ep.coverage.covered(), ep.visited, ep.current(), ep.remaining_budget(),
                     ep.config.horizon - ep.step)
                .route;
  }
  if (plan_.empty()) {
    int nearest = feasible.front();
    for (int a : feasible)
      if (ep.instance.distance(ep.current(), a) < ep.instance.distance(ep.current(), nearest)) nearest = a;
    return nearest;
  }
  const int next = plan_.front();
  plan_.erase(plan_.begin());
  return next;
}

}  // namespace explore
