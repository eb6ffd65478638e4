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

/// local_id of an object that no listed node newly covers.
constexpr std::uint32_t kNoLocalId = 0xffffffffu;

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
  // Each node's objects not covered before the plan, renumbered densely: the moves below read these
  // lists millions of times, and most of a node's objects are already covered late in an episode.
  // hits(v) is empty for a node outside the candidates and the route.
  std::vector<std::uint32_t> local_id(inst.object_count(), kNoLocalId);
  std::vector<std::uint32_t> hit_begin(static_cast<std::size_t>(n) + 1, 0), hit_ids;
  std::vector<int> listed = candidates;
  listed.insert(listed.end(), plan.route.begin(), plan.route.end());
  std::sort(listed.begin(), listed.end());
  listed.erase(std::unique(listed.begin(), listed.end()), listed.end());
  std::uint32_t local_count = 0;
  {
    std::size_t next = 0;
    for (int v = 0; v < n; ++v) {
      hit_begin[static_cast<std::size_t>(v)] = static_cast<std::uint32_t>(hit_ids.size());
      if (next == listed.size() || listed[next] != v) continue;
      ++next;
      for (std::uint32_t id : inst.object_hits[v]) {
        if (covered[id]) continue;
        if (local_id[id] == kNoLocalId) local_id[id] = local_count++;
        hit_ids.push_back(local_id[id]);
      }
    }
    hit_begin[static_cast<std::size_t>(n)] = static_cast<std::uint32_t>(hit_ids.size());
  }
  const auto hits_of = [&](int v) {
    return std::pair<const std::uint32_t*, const std::uint32_t*>(hit_ids.data() + hit_begin[v],
                                                                 hit_ids.data() + hit_begin[v + 1]);
  };
  // The inverse: the listed nodes that cover each renumbered object.
  std::vector<std::uint32_t> node_begin(local_count + 1, 0), nodes_of(hit_ids.size());
  for (std::uint32_t o : hit_ids) ++node_begin[o + 1];
  for (std::uint32_t o = 0; o < local_count; ++o) node_begin[o + 1] += node_begin[o];
  {
    std::vector<std::uint32_t> fill(node_begin.begin(), node_begin.end() - 1);
    for (int v : listed)
      for (std::uint32_t k = hit_begin[v]; k < hit_begin[v + 1]; ++k)
        nodes_of[fill[hit_ids[k]]++] = static_cast<std::uint32_t>(v);
  }
  // times[o]: how many route nodes cover object o (objects covered before the plan are never counted).
  std::vector<std::uint32_t> times(local_count, 0);
  auto count = [&](int v, int by) {
    const auto [b, e] = hits_of(v);
    for (const std::uint32_t* o = b; o != e; ++o)
      times[*o] = static_cast<std::uint32_t>(static_cast<int>(times[*o]) + by);
  };
  for (int v : plan.route) count(v, +1);
  // What v adds to the route as the counts stand, and what u alone holds in it.
  auto adds = [&](int v) {
    long g = 0;
    const auto [b, e] = hits_of(v);
    for (const std::uint32_t* o = b; o != e; ++o) g += times[*o] == 0;
    return g;
  };
  auto holds_alone = [&](int u) {
    long g = 0;
    const auto [b, e] = hits_of(u);
    for (const std::uint32_t* o = b; o != e; ++o) g += times[*o] == 1;
    return g;
  };
  plan.cost = path_length(current, plan.route, d);
  // Whether 2-opt has nothing left to improve on the route: then a route changed from it is 2-opt'd
  // trying first only the moves that remove a new edge (route.h), with the same result.
  bool route_converged = plan.two_opt_settled || two_opt_converged(current, plan.route, d);
  std::vector<std::size_t> fresh;
  std::vector<int> place_in_plan;  // a node's index in plan.route, or -1
  const auto place_plan = [&] {
    place_in_plan.assign(static_cast<std::size_t>(n), -1);
    for (std::size_t k = 0; k < plan.route.size(); ++k) place_in_plan[plan.route[k]] = static_cast<int>(k);
  };
  place_plan();
  // 2-opt of a route changed from plan.route, bit for bit a full run.
  const auto two_opt_from_plan = [&](std::vector<int>& route, TwoOptRun& run) {
    const bool known = route_converged && new_edges(
                                              plan.route, route, [&](int v) { return long{place_in_plan[v]}; }, fresh);
    return two_opt(current, route, d, known ? &fresh : nullptr, run);
  };

  std::vector<Move> moves;
  std::vector<int> without;
  std::vector<std::uint32_t> shares(static_cast<std::size_t>(n), 0);  // == stamp: shares with the node swapped out
  std::uint32_t stamp = 0;
  // The refill's state, by place in `outside`: each node's insertion, what it adds, whether it is in.
  std::vector<CachedInsertion> start_insertion, insertion;
  std::vector<long> start_gain, gain;
  std::vector<std::uint8_t> taken;
  std::vector<int> outside_index(static_cast<std::size_t>(n), -1);  // a node's place in `outside`, or -1
  for (int done = 0; done < max_moves; ++done) {
    moves.clear();
    std::vector<std::pair<long, int>> outside;  // (what it adds, node), most first
    for (int v : candidates)
      if (!in_route[v]) outside.emplace_back(adds(v), v);
    std::sort(outside.begin(), outside.end(), [](const auto& a, const auto& b) {
      return a.first != b.first ? a.first > b.first : a.second < b.second;
    });
    std::fill(outside_index.begin(), outside_index.end(), -1);
    for (std::size_t k = 0; k < outside.size(); ++k) outside_index[outside[k].second] = static_cast<int>(k);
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
      // The route without u, made when a swap is first priced (most u have none).
      bool have_without = false;
      double cost_without = 0;
      bool marked = false;
      for (const auto& [g_with_u, v] : outside) {
        // v adds at most g_with_u + loss without u, so the swap gains at most g_with_u: a positive
        // swap must beat the best move so far; an even swap (the same gain, a shorter route) is
        // looked for only while no move raises the gain.
        if (best_delta > 0 && g_with_u <= best_delta) break;
        // Without u, only the nodes that share an object u held alone add more than the sorted list
        // says: a node that adds less than u held needs its recount only if it is one of them (marked
        // once per u, when first needed: now u's objects of count 0 are those it held alone).
        if (g_with_u < loss && !marked) {
          marked = true, ++stamp;
          const auto [b, e] = hits_of(u);
          for (const std::uint32_t* o = b; o != e; ++o)
            if (times[*o] == 0)
              for (std::uint32_t k = node_begin[*o]; k < node_begin[*o + 1]; ++k) shares[nodes_of[k]] = stamp;
        }
        const long delta = (g_with_u >= loss || shares[v] == stamp ? adds(v) : g_with_u) - loss;
        if (delta < 0 || (delta == 0 && best_delta > 0)) continue;
        if (!have_without) {
          have_without = true;
          without = plan.route;
          without.erase(without.begin() + static_cast<long>(i));
          cost_without = path_length(current, without, d);
        }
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
    // The first ejection does not depend on v (the whole route, the counts of the whole route): it is
    // chosen once per round, when first needed.
    struct Ejection {
      bool known = false;
      std::size_t index = 0;
      long lost = 0;
      double length = 0;  ///< of the route without it
    } first_ejection;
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
        const bool first = ejected.empty();
        std::size_t eject = 0;
        long eject_lost = 0;
        if (first && first_ejection.known) {
          eject = first_ejection.index, eject_lost = first_ejection.lost;
        } else {
          double eject_score = -1;
          for (std::size_t k = 0; k < left.size(); ++k) {
            const int prev = k == 0 ? current : left[k - 1];
            double saved = d(prev, left[k]);
            if (k + 1 < left.size()) saved += d(left[k], left[k + 1]) - d(prev, left[k + 1]);
            const double score = std::max(saved, 0.0) / (static_cast<double>(holds_alone(left[k])) + 1e-9);
            if (score > eject_score) eject_score = score, eject = k;
          }
          eject_lost = holds_alone(left[eject]);
        }
        lost += eject_lost;
        count(left[eject], -1);
        ejected.push_back(left[eject]);
        left.erase(left.begin() + static_cast<long>(eject));
        if (first && first_ejection.known) {
          length = first_ejection.length;
        } else {
          length = path_length(current, left, d);
          if (first) first_ejection = {true, eject, eject_lost, length};
        }
      }
      // The refill by gain per metre, then by gain alone (a binding horizon): the better one is offered.
      // Both start from the route with v put in. Each outside node's insertion into the growing route
      // is kept (InsertedNode) and what it adds is counted down as the refill covers objects, so that a
      // refill step costs one pass over the outside nodes.
      const double v_extra = cheapest_insertion(current, left, v, d, pos);
      if (length + v_extra <= budget_left && static_cast<int>(left.size()) < steps_left) {
        std::vector<int> start = left;
        start.insert(start.begin() + static_cast<long>(pos), v);
        TwoOptRun start_run;
        const double start_length = two_opt_from_plan(start, start_run);
        const long v_gain = adds(v);
        count(v, +1);
        // Priced only when the route has room for a refill (with a binding horizon it often has none).
        if (static_cast<int>(start.size()) < steps_left) {
          start_insertion.resize(outside.size());
          start_gain.resize(outside.size());
          for (std::size_t k = 0; k < outside.size(); ++k) {  // gains only fall: a node adding nothing stays out
            start_gain[k] = adds(outside[k].second);
            if (start_gain[k] > 0)
              start_insertion[k].extra =
                  cheapest_insertion(current, start, outside[k].second, d, start_insertion[k].pos);
          }
        }
        for (const bool per_metre : {true, false}) {
          std::vector<int> filled = start, added = {v};
          double filled_length = start_length;
          long gained = v_gain;
          TwoOptRun run = start_run;
          if (static_cast<int>(filled.size()) < steps_left) {
            insertion = start_insertion;
            gain = start_gain;
            taken.assign(outside.size(), 0);
            taken[static_cast<std::size_t>(outside_index[v])] = 1;
          }
          while (static_cast<int>(filled.size()) < steps_left) {
            std::size_t best = outside.size();
            if (per_metre) {
              double best_score = 0;
              for (std::size_t k = 0; k < outside.size(); ++k) {
                if (taken[k] || gain[k] <= 0) continue;
                const double e = insertion[k].extra;
                if (filled_length + e > budget_left) continue;
                const double score = static_cast<double>(gain[k]) / std::max(e, 1e-6);
                if (score > best_score) best_score = score, best = k;
              }
            } else {
              // The node of most gain that fits, the earliest in `outside` among equals.
              long best_gain = 0;
              for (std::size_t k = 0; k < outside.size(); ++k)
                if (!taken[k] && gain[k] > best_gain && filled_length + insertion[k].extra <= budget_left)
                  best_gain = gain[k], best = k;
            }
            if (best == outside.size()) break;
            const int x = outside[best].second;
            gained += gain[best];
            {  // the objects x covers first are no longer added by the nodes that share them
              const auto [hb, he] = hits_of(x);
              for (const std::uint32_t* o = hb; o != he; ++o)
                if (times[*o] == 0)
                  for (std::uint32_t k = node_begin[*o]; k < node_begin[*o + 1]; ++k)
                    if (outside_index[nodes_of[k]] >= 0) --gain[static_cast<std::size_t>(outside_index[nodes_of[k]])];
            }
            count(x, +1), added.push_back(x), taken[best] = 1;
            const std::size_t old_size = filled.size(), x_pos = insertion[best].pos;
            filled.insert(filled.begin() + static_cast<long>(x_pos), x);
            filled_length = two_opt(current, filled, d, x_pos, run);
            const bool reordered = run.reversed;
            const InsertedNode<decltype(d)> inserted(current, filled, x, x_pos, old_size, d);
            for (std::size_t k = 0; k < outside.size(); ++k) {
              if (taken[k] || gain[k] <= 0) continue;
              if (reordered)
                insertion[k].extra = cheapest_insertion(current, filled, outside[k].second, d, insertion[k].pos);
              else
                inserted.update(outside[k].second, insertion[k]);
            }
          }
          for (std::size_t k = 1; k < added.size(); ++k) count(added[k], -1);
          const long delta = gained - lost;
          if (delta <= best_delta) continue;
          moves.push_back({delta, filled_length, -2, v, 0, std::move(filled)});
          best_delta = delta;
        }
        count(v, -1);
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
      TwoOptRun run;
      const double length = two_opt_from_plan(route, run);
      if (length > budget_left || (m.delta == 0 && length >= plan.cost - 1e-9)) continue;
      for (int u : plan.route)  // what left the route
        if (std::find(route.begin(), route.end(), u) == route.end()) count(u, -1), in_route[u] = 0;
      for (int v : route)  // what entered it
        if (!in_route[v]) count(v, +1), in_route[v] = 1;
      plan.route = std::move(route);
      plan.cost = length;
      plan.gain += static_cast<std::size_t>(m.delta);
      route_converged = run.converged;
      place_plan();
      moved = true;
      break;
    }
    if (!moved) break;
  }
  plan.two_opt_settled = route_converged;
  return plan;
}

}  // namespace explore
