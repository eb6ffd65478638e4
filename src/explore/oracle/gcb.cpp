#include "explore/oracle/gcb.h"

#include <algorithm>

#include "explore/oracle/route.h"

namespace explore {

namespace {

std::size_t marginal(const ProblemInstance& inst, const std::vector<std::uint8_t>& covered, int n) {
  std::size_t g = 0;
  for (std::uint32_t id : inst.object_hits[n]) g += covered[id] == 0;
  return g;
}

std::size_t cover(const ProblemInstance& inst, std::vector<std::uint8_t>& covered, int n) {
  std::size_t g = 0;
  for (std::uint32_t id : inst.object_hits[n])
    if (!covered[id]) covered[id] = 1, ++g;
  return g;
}

}  // namespace

OraclePlan plan_gcb(const ProblemInstance& inst, const std::vector<std::uint8_t>& covered_in,
                    const std::vector<std::uint8_t>& visited, int current, double budget_left, int steps_left) {
  OraclePlan plan;
  if (steps_left <= 0) return plan;
  const auto d = [&inst](int a, int b) { return inst.distance(a, b); };
  // Candidates: unvisited, reachable directly, with something to gain.
  std::vector<int> candidates;
  std::vector<std::size_t> gain(inst.nodes.size(), 0);
  for (int v = 0; v < static_cast<int>(inst.nodes.size()); ++v) {
    if (visited[v] || d(current, v) > budget_left) continue;
    gain[v] = marginal(inst, covered_in, v);
    if (gain[v] > 0) candidates.push_back(v);
  }
  if (candidates.empty()) return plan;

  // Best single node (the GCB safeguard against a poor ratio-greedy run).
  int best_single = candidates.front();
  for (int v : candidates)
    if (gain[v] > gain[best_single] || (gain[v] == gain[best_single] && d(current, v) < d(current, best_single)))
      best_single = v;

  std::vector<std::uint8_t> covered = covered_in;
  std::vector<std::uint8_t> in_route(inst.nodes.size(), 0);
  while (static_cast<int>(plan.route.size()) < steps_left) {
    int best = -1;
    std::size_t best_pos = 0;
    double best_ratio = -1, best_extra = 0;
    for (int v : candidates) {
      if (in_route[v] || gain[v] == 0) continue;
      std::size_t pos;
      const double extra = cheapest_insertion(current, plan.route, v, d, pos);
      if (plan.cost + extra > budget_left) continue;
      const double ratio = static_cast<double>(gain[v]) / std::max(extra, 1e-6);
      if (ratio > best_ratio) best_ratio = ratio, best = v, best_pos = pos, best_extra = extra;
    }
    if (best < 0) break;
    plan.route.insert(plan.route.begin() + static_cast<long>(best_pos), best);
    in_route[best] = 1;
    plan.cost += best_extra;
    plan.gain += cover(inst, covered, best);
    plan.cost = two_opt(current, plan.route, d);
    for (int v : candidates)
      if (!in_route[v] && gain[v] > 0) gain[v] = marginal(inst, covered, v);
  }
  const std::size_t single_gain = marginal(inst, covered_in, best_single);
  if (single_gain > plan.gain) {
    plan.route = {best_single};
    plan.gain = single_gain;
    plan.cost = d(current, best_single);
  }
  return plan;
}

std::size_t oracle_rollout_gain(const ProblemInstance& inst, std::vector<std::uint8_t> covered,
                                std::vector<std::uint8_t> visited, int current, double budget, double cost,
                                int steps_left, const OracleConfig& config) {
  if (!config.replan) return plan_gcb(inst, covered, visited, current, budget - cost, steps_left).gain;
  std::size_t total = 0;
  while (steps_left > 0) {
    const OraclePlan plan = plan_gcb(inst, covered, visited, current, budget - cost, steps_left);
    if (plan.route.empty()) break;  // nothing left to gain within the budget
    const int next = plan.route.front();
    cost += inst.distance(current, next);
    current = next;
    visited[next] = 1;
    total += cover(inst, covered, next);
    --steps_left;
  }
  return total;
}

}  // namespace explore
