#include "explore/oracle/local_search.h"

#include <algorithm>
#include <tuple>

#include "explore/oracle/coverage_sets.h"
#include "explore/oracle/route.h"

namespace explore {

namespace {

/// Outside nodes tried per round by destroy and repair (each try costs about one GCB plan of the
/// freed budget).
constexpr int kRepairCandidates = 8;

/// One candidate move: put `in` into the route (at `pos` of the route without position `out`, or of
/// the whole route when out < 0), raising the gain by `delta` at the estimated length `cost`.
struct Move {
  long delta = 0;
  double cost = 0;
  int out = -1;
  int in = -1;
  std::size_t pos = 0;
  std::vector<int> route;                ///< an ejection's whole new route (out = -2), before 2-opt
  bool operator<(const Move& o) const {  // best first: more gain, then shorter, then a fixed order
    return std::tie(o.delta, cost, out, in) < std::tie(delta, o.cost, o.out, o.in);
  }
};

}  // namespace

OraclePlan improve_plan(const ProblemInstance& inst, const std::vector<std::uint8_t>& covered,
                        const std::vector<std::uint8_t>& visited, int current, double budget_left, int steps_left,
                        OraclePlan plan, int max_moves) {
  if (steps_left <= 0) return plan;
  const auto d = [&inst](int a, int b) { return inst.distance(a, b); };
  const int n = static_cast<int>(inst.nodes.size());
  std::vector<std::uint8_t> in_route(static_cast<std::size_t>(n), 0);
  for (int v : plan.route) in_route[static_cast<std::size_t>(v)] = 1;
  // The nodes that can enter: unvisited, reachable within the budget, with something of their own.
  const std::vector<int> candidates = plan_candidates(inst, covered, visited, current, budget_left);
  // times[o]: how many route nodes cover object o (objects covered before the plan are never counted).
  std::vector<std::uint32_t> times(inst.object_count(), 0);
  auto count = [&](int v, int by) {
    for (std::uint32_t id : inst.object_hits[v])
      if (!covered[id]) times[id] = static_cast<std::uint32_t>(static_cast<int>(times[id]) + by);
  };
  for (int v : plan.route) count(v, +1);
  // What v adds to the route as the counts stand, and what u alone holds in it.
  auto adds = [&](int v) {
    long g = 0;
    for (std::uint32_t id : inst.object_hits[v]) g += !covered[id] && times[id] == 0;
    return g;
  };
  auto holds_alone = [&](int u) {
    long g = 0;
    for (std::uint32_t id : inst.object_hits[u]) g += !covered[id] && times[id] == 1;
    return g;
  };
  plan.cost = path_length(current, plan.route, d);

  std::vector<Move> moves;
  std::vector<int> without;
  for (int done = 0; done < max_moves; ++done) {
    moves.clear();
    std::vector<std::pair<long, int>> outside;  // (what it adds, node), most first
    for (int v : candidates)
      if (!in_route[v]) outside.emplace_back(adds(v), v);
    std::sort(outside.begin(), outside.end(), [](const auto& a, const auto& b) {
      return a.first != b.first ? a.first > b.first : a.second < b.second;
    });
    long best_delta = 0;  // the best positive gain found so far: moves that cannot beat it are skipped
    if (static_cast<int>(plan.route.size()) < steps_left) {
      // Also into the route driven the other way round: the end of an open path is free, so a node
      // beyond the route's first node may fit only once the route is turned.
      const std::vector<int> turned(plan.route.rbegin(), plan.route.rend());
      const double turned_cost = path_length(current, turned, d);
      for (const auto& [g, v] : outside) {
        if (g <= 0) break;
        std::size_t pos;
        const double extra = cheapest_insertion(current, plan.route, v, d, pos);
        if (plan.cost + extra <= budget_left) {
          moves.push_back({g, plan.cost + extra, -1, v, pos, {}});
        } else {
          const double turned_extra = cheapest_insertion(current, turned, v, d, pos);
          if (turned_cost + turned_extra > budget_left) continue;
          std::vector<int> route = turned;
          route.insert(route.begin() + static_cast<long>(pos), v);
          moves.push_back({g, turned_cost + turned_extra, -2, v, 0, std::move(route)});
        }
        best_delta = std::max(best_delta, g);
      }
    }
    for (std::size_t i = 0; i < plan.route.size(); ++i) {
      const int u = plan.route[i];
      const long loss = holds_alone(u);
      count(u, -1);
      without = plan.route;
      without.erase(without.begin() + static_cast<long>(i));
      const double cost_without = path_length(current, without, d);
      for (const auto& [g_with_u, v] : outside) {
        // v adds at most g_with_u + loss without u, so the swap gains at most g_with_u: a positive
        // swap must beat the best move so far; an even swap (the same gain, a shorter route) is
        // looked for only while no move raises the gain.
        if (best_delta > 0 && g_with_u <= best_delta) break;
        const long delta = adds(v) - loss;
        if (delta < 0 || (delta == 0 && best_delta > 0)) continue;
        std::size_t pos;
        const double cost = cost_without + cheapest_insertion(current, without, v, d, pos);
        if (cost > budget_left || (delta == 0 && cost >= plan.cost - 1e-9)) continue;
        moves.push_back({delta, cost, static_cast<int>(i), v, pos, {}});
        best_delta = std::max(best_delta, delta);
      }
      count(u, +1);
    }
    // Destroy and repair, for a budget that binds: v goes in, route nodes come out (most metres saved
    // per object lost first) until v fits, and the freed budget is refilled greedily.
    // Unlike a swap it refills; it reaches a far group of nodes that a route of
    // near nodes has no room left for, which no single insertion or swap can. Tried for the
    // kRepairCandidates outside nodes that add the most.
    int tried = 0;
    for (const auto& [g_with_all, v] : outside) {
      if (g_with_all <= 0 || tried++ == kRepairCandidates) break;
      std::vector<int> left = plan.route, ejected;
      long lost = 0;
      double length = plan.cost;
      std::size_t pos = 0;
      for (;;) {
        const double extra = cheapest_insertion(current, left, v, d, pos);
        if ((length + extra <= budget_left && static_cast<int>(left.size()) < steps_left) || left.empty()) break;
        std::size_t eject = 0;
        double eject_score = -1;
        for (std::size_t k = 0; k < left.size(); ++k) {
          const int prev = k == 0 ? current : left[k - 1];
          double saved = d(prev, left[k]);
          if (k + 1 < left.size()) saved += d(left[k], left[k + 1]) - d(prev, left[k + 1]);
          const double score = std::max(saved, 0.0) / (static_cast<double>(holds_alone(left[k])) + 1e-9);
          if (score > eject_score) eject_score = score, eject = k;
        }
        lost += holds_alone(left[eject]);
        count(left[eject], -1);
        ejected.push_back(left[eject]);
        left.erase(left.begin() + static_cast<long>(eject));
        length = path_length(current, left, d);
      }
      // The refill by gain per metre, then by gain alone (a binding horizon): the better one is offered.
      for (const bool per_metre : {true, false}) {
        std::vector<int> filled = left, added;
        double filled_length = length;
        long gained = 0;
        const double extra = cheapest_insertion(current, filled, v, d, pos);
        if (filled_length + extra > budget_left || static_cast<int>(filled.size()) >= steps_left) break;
        gained += adds(v);
        count(v, +1), added.push_back(v);
        filled.insert(filled.begin() + static_cast<long>(pos), v);
        filled_length = two_opt(current, filled, d);
        while (static_cast<int>(filled.size()) < steps_left) {
          int best = -1;
          std::size_t best_pos = 0;
          double best_score = 0;
          long best_gain = 0;
          for (const auto& [unused, x] : outside) {
            if (std::find(added.begin(), added.end(), x) != added.end()) continue;
            const long g = adds(x);
            if (g <= 0) continue;
            std::size_t p;
            const double e = cheapest_insertion(current, filled, x, d, p);
            if (filled_length + e > budget_left) continue;
            const double score = per_metre ? static_cast<double>(g) / std::max(e, 1e-6) : static_cast<double>(g);
            if (score > best_score) best_score = score, best = x, best_pos = p, best_gain = g;
          }
          if (best < 0) break;
          gained += best_gain;
          count(best, +1), added.push_back(best);
          filled.insert(filled.begin() + static_cast<long>(best_pos), best);
          filled_length = two_opt(current, filled, d);
        }
        for (int x : added) count(x, -1);
        const long delta = gained - lost;
        if (delta <= best_delta) continue;
        moves.push_back({delta, filled_length, -2, v, 0, std::move(filled)});
        best_delta = delta;
      }
      for (int u : ejected) count(u, +1);
    }
    // The best move whose re-ordered route keeps within the budget on its exact length.
    std::sort(moves.begin(), moves.end());
    bool moved = false;
    for (const Move& m : moves) {
      std::vector<int> route = m.out == -2 ? m.route : plan.route;
      if (m.out >= 0) route.erase(route.begin() + m.out);
      if (m.out != -2) route.insert(route.begin() + static_cast<long>(m.pos), m.in);
      const double length = two_opt(current, route, d);
      if (length > budget_left || (m.delta == 0 && length >= plan.cost - 1e-9)) continue;
      for (int u : plan.route)  // what left the route
        if (std::find(route.begin(), route.end(), u) == route.end()) count(u, -1), in_route[u] = 0;
      for (int v : route)  // what entered it
        if (!in_route[v]) count(v, +1), in_route[v] = 1;
      plan.route = std::move(route);
      plan.cost = length;
      plan.gain += static_cast<std::size_t>(m.delta);
      moved = true;
      break;
    }
    if (!moved) break;
  }
  return plan;
}

}  // namespace explore
