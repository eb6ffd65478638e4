#include "explore/oracle/gcb.h"

#include <algorithm>
#include <cmath>

#include "explore/oracle/route.h"

namespace explore {

OraclePlan plan_gcb(const ProblemInstance& inst, const std::vector<std::uint8_t>& covered_in,
                    const std::vector<std::uint8_t>& visited, int current, double budget_left, int steps_left,
                    double exponent) {
  OraclePlan plan;
  if (steps_left <= 0) return plan;
  const auto d = [&inst](int a, int b) { return inst.distance(a, b); };
  // Candidates: unvisited, reachable directly, with something to gain.
  std::vector<int> candidates;
  std::vector<std::size_t> gain(inst.nodes.size(), 0);
  for (int v = 0; v < static_cast<int>(inst.nodes.size()); ++v) {
    // Every candidate is then in the current node's connected part of the world, and so are all the
    // distances among them and the route: no insertion below can cost +inf.
    if (visited[v] || d(current, v) > budget_left || !reachable(d(current, v))) continue;
    gain[v] = newly_covered(inst, covered_in, v);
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
  // With the object -> nodes index, an addition lowers the gains of exactly the candidates that cover
  // an object it newly covered (the same integers as recounting every candidate, at a fraction of the cost).
  const bool indexed = !inst.object_node_begin.empty();
  std::vector<std::uint8_t> candidate;
  if (indexed) {
    candidate.assign(inst.nodes.size(), 0);
    for (int v : candidates) candidate[v] = 1;
  }
  // Each candidate's cheapest insertion is kept between additions (InsertedNode, oracle/route.h) and
  // recomputed when 2-opt reordered the route.
  struct Insertion : CachedInsertion {
    double scaled_for = -1, scaled = 1;  ///< extra^exponent, for the extra it was computed from
  };
  const auto scale = [exponent](double x) { return std::pow(x, exponent); };
  std::vector<Insertion> insertion(inst.nodes.size());
  auto recompute = [&](int v) { insertion[v].extra = cheapest_insertion(current, plan.route, v, d, insertion[v].pos); };
  for (int v : candidates) recompute(v);
  std::vector<int> before_two_opt;
  while (static_cast<int>(plan.route.size()) < steps_left) {
    int best = -1;
    std::size_t best_pos = 0;
    double best_ratio = -1, best_extra = 0;
    for (int v : candidates) {
      if (in_route[v] || gain[v] == 0) continue;
      const double extra = insertion[v].extra;
      if (plan.cost + extra > budget_left) continue;
      // r = 1 keeps the original expression (bit for bit); r = 0 is the gain alone.
      double ratio;
      if (exponent == 1.0) {
        ratio = static_cast<double>(gain[v]) / std::max(extra, 1e-6);
      } else if (exponent == 0.0) {
        ratio = static_cast<double>(gain[v]);
      } else {
        // extra^r is kept per candidate: its insertion changes far less often than it is read.
        Insertion& ins = insertion[v];
        if (ins.scaled_for != extra) ins.scaled_for = extra, ins.scaled = scale(std::max(extra, 1e-6));
        ratio = static_cast<double>(gain[v]) / ins.scaled;
      }
      if (ratio > best_ratio) best_ratio = ratio, best = v, best_pos = insertion[v].pos, best_extra = extra;
    }
    if (best < 0) break;
    const std::size_t old_size = plan.route.size();
    plan.route.insert(plan.route.begin() + static_cast<long>(best_pos), best);
    in_route[best] = 1;
    plan.cost += best_extra;
    before_two_opt = plan.route;
    plan.cost = two_opt(current, plan.route, d);
    const bool reordered = before_two_opt != plan.route;
    const InsertedNode<decltype(d)> inserted(current, plan.route, best, best_pos, old_size, d);
    for (int v : candidates) {
      if (in_route[v] || gain[v] == 0) continue;
      if (reordered) {  // 2-opt moved every edge
        recompute(v);
        continue;
      }
      inserted.update(v, insertion[v]);
    }
    if (indexed) {
      candidate[best] = 0;
      for (std::uint32_t id : inst.object_hits[best]) {
        if (covered[id]) continue;
        covered[id] = 1, ++plan.gain;
        for (std::uint32_t k = inst.object_node_begin[id]; k < inst.object_node_begin[id + 1]; ++k)
          if (candidate[inst.object_nodes[k]]) --gain[inst.object_nodes[k]];
      }
    } else {
      plan.gain += cover_node(inst, covered, best);
      for (int v : candidates)
        if (!in_route[v] && gain[v] > 0) gain[v] = newly_covered(inst, covered, v);
    }
    // Drop the nodes that can no longer be chosen (in the route, or nothing left to gain: gains only
    // fall), keeping the order, so that the scans above shrink as the route grows.
    candidates.erase(
        std::remove_if(candidates.begin(), candidates.end(), [&](int v) { return in_route[v] || gain[v] == 0; }),
        candidates.end());
  }
  const std::size_t single_gain = newly_covered(inst, covered_in, best_single);
  if (single_gain > plan.gain) {
    plan.route = {best_single};
    plan.gain = single_gain;
    plan.cost = d(current, best_single);
  }
  return plan;
}

}  // namespace explore
