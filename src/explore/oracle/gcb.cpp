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
  // recomputed when 2-opt reordered the route. Gain alone (r = 0) needs no cache: the choice is the
  // first candidate of most gain that fits, so only the candidates that beat the best gain seen so far
  // in the scan are priced, from scratch (a cached insertion equals a fresh one bit for bit).
  const bool gain_alone = exponent == 0.0;
  struct Insertion : CachedInsertion {
    double scaled_for = -1, scaled = 1;  ///< extra^exponent, for the extra it was computed from
  };
  const auto scale = [exponent](double x) { return std::pow(x, exponent); };
  std::vector<Insertion> insertion(gain_alone ? 0 : inst.nodes.size());
  auto recompute = [&](int v) { insertion[v].extra = cheapest_insertion(current, plan.route, v, d, insertion[v].pos); };
  if (!gain_alone)
    for (int v : candidates) recompute(v);
  // The ratio gain / extra^r of a cached candidate; r = 1 keeps the original expression (bit for bit).
  const auto ratio_of = [&](int v) {
    const double extra = insertion[v].extra;
    if (exponent == 1.0) return static_cast<double>(gain[v]) / std::max(extra, 1e-6);
    // extra^r is kept per candidate: its insertion changes far less often than it is read.
    Insertion& ins = insertion[v];
    if (ins.scaled_for != extra) ins.scaled_for = extra, ins.scaled = scale(std::max(extra, 1e-6));
    return static_cast<double>(gain[v]) / ins.scaled;
  };
  // The best addition: the largest ratio among the candidates that fit (the first of equals, in
  // candidate order). With a cache, the pass that updates the insertions after an addition finds the
  // next one as it goes (below); this scan is the first step's and gain alone's.
  int best = -1;
  std::size_t best_pos = 0;
  double best_ratio = -1, best_extra = 0;
  const auto fits = [&](double extra) { return plan.cost + extra <= budget_left; };
  const auto offer = [&](int v, double extra, std::size_t pos, double ratio) {
    if (ratio > best_ratio) best_ratio = ratio, best = v, best_pos = pos, best_extra = extra;
  };
  const auto scan = [&] {
    best = -1, best_ratio = -1;
    for (int v : candidates) {
      if (gain_alone) {
        if (static_cast<double>(gain[v]) <= best_ratio) continue;
        std::size_t pos;
        const double extra = cheapest_insertion(current, plan.route, v, d, pos);
        if (fits(extra)) offer(v, extra, pos, static_cast<double>(gain[v]));
      } else if (fits(insertion[v].extra)) {
        offer(v, insertion[v].extra, insertion[v].pos, ratio_of(v));
      }
    }
  };
  scan();
  TwoOptRun two_opt_run;  // the empty route: converged, no move to try
  while (static_cast<int>(plan.route.size()) < steps_left && best >= 0) {
    const int added = best;
    const std::size_t old_size = plan.route.size(), added_pos = best_pos;
    plan.route.insert(plan.route.begin() + static_cast<long>(added_pos), added);
    in_route[added] = 1;
    plan.cost += best_extra;
    plan.cost = two_opt(current, plan.route, d, added_pos, two_opt_run);
    // The gains first (they do not depend on the route), then one pass over the candidates that drops
    // those that can no longer be chosen (in the route, or nothing left to gain: gains only fall),
    // keeping the order, so that the scans shrink as the route grows.
    if (indexed) {
      candidate[added] = 0;
      for (std::uint32_t id : inst.object_hits[added]) {
        if (covered[id]) continue;
        covered[id] = 1, ++plan.gain;
        for (std::uint32_t k = inst.object_node_begin[id]; k < inst.object_node_begin[id + 1]; ++k)
          if (candidate[inst.object_nodes[k]]) --gain[inst.object_nodes[k]];
      }
    } else {
      plan.gain += cover_node(inst, covered, added);
      for (int v : candidates)
        if (!in_route[v] && gain[v] > 0) gain[v] = newly_covered(inst, covered, v);
    }
    const auto dropped = [&](int v) { return in_route[v] || gain[v] == 0; };
    if (gain_alone) {
      candidates.erase(std::remove_if(candidates.begin(), candidates.end(), dropped), candidates.end());
      scan();
      continue;
    }
    const bool reordered = two_opt_run.reversed;  // 2-opt moved every edge
    const InsertedNode<decltype(d)> inserted(current, plan.route, added, added_pos, old_size, d);
    best = -1, best_ratio = -1;
    std::size_t kept = 0;
    for (const int v : candidates) {
      if (dropped(v)) continue;
      candidates[kept++] = v;
      if (reordered)
        recompute(v);
      else
        inserted.update(v, insertion[v]);
      if (fits(insertion[v].extra)) offer(v, insertion[v].extra, insertion[v].pos, ratio_of(v));
    }
    candidates.resize(kept);
  }
  plan.two_opt_settled = two_opt_run.converged;
  const std::size_t single_gain = newly_covered(inst, covered_in, best_single);
  if (single_gain > plan.gain) {
    plan.route = {best_single};
    plan.gain = single_gain;
    plan.cost = d(current, best_single);
    plan.two_opt_settled = true;  // one node: nothing to reverse
  }
  return plan;
}

}  // namespace explore
