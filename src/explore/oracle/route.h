#pragma once
// Open travelling-salesman paths from a fixed start: the route-cost model of the oracle. Templates on
// the distance function `D` (any callable double(int, int)), so that the oracle's table lookup is
// inlined into these loops: they run millions of times per training iteration.
#include <algorithm>
#include <functional>
#include <limits>
#include <vector>

namespace explore {

/// Distance between two node indices (tests use it; the oracle passes a lambda).
using DistanceFn = std::function<double(int, int)>;

/// Length of the open path start → route[0] → route[1] → ...
template <class D>
double path_length(int start, const std::vector<int>& route, const D& d) {
  double len = 0;
  int prev = start;
  for (int n : route) {
    len += d(prev, n);
    prev = n;
  }
  return len;
}

/// Cheapest insertion of `node` into the open path from `start`: returns the extra length and sets
/// `position` (the index in `route` before which it goes; route.size() = append at the end).
template <class D>
double cheapest_insertion(int start, const std::vector<int>& route, int node, const D& d, std::size_t& position) {
  // Appending after the last node (the end of an open path is free).
  position = route.size();
  double best = d(route.empty() ? start : route.back(), node);
  int prev = start;
  for (std::size_t i = 0; i < route.size(); ++i) {
    const double extra = d(prev, node) + d(node, route[i]) - d(prev, route[i]);
    if (extra < best) best = extra, position = i;
    prev = route[i];
  }
  return best;
}

/// A node's cheapest insertion into a route, kept while the route grows (see InsertedNode).
struct CachedInsertion {
  double extra = 0;
  std::size_t pos = 0;  ///< before route[pos]; route.size() = append
};

/// One node put into a route at `pos` without reordering the rest, and what every cached insertion
/// needs to follow it: inserting into edge (u, w) leaves every other edge's insertion cost as it was
/// (the same floating-point expression on the same distances), so a cached insertion is recomputed only
/// when its own edge was the one split. The result equals cheapest_insertion bit for bit, ties included
/// (appending first, then the earliest edge). Distances must be symmetric bit for bit (distance() depends
/// on |dx|, |dy|, |dz| only), so d(node, v) stands for d(v, node): rows of the table, read along v.
template <class D>
class InsertedNode {
 public:
  /// `route` already holds `node` at `pos`; it had `old_size` nodes before.
  InsertedNode(int start, const std::vector<int>& route, int node, std::size_t pos, std::size_t old_size, const D& d)
      : start_(start), route_(route), node_(node), pos_(pos), old_size_(old_size), d_(d) {
    prev_ = pos == 0 ? start : route[pos - 1];
    has_next_ = pos + 1 < route.size();
    next_ = has_next_ ? route[pos + 1] : -1;
    prev_node_ = d(prev_, node);
    node_next_ = has_next_ ? d(node, next_) : 0.0;
  }

  /// Brings v's cached insertion up to date with the route.
  void update(int v, CachedInsertion& ins) const {
    const bool was_append = ins.pos == old_size_;
    if (ins.pos == pos_) {  // its edge was split (or its append end moved)
      ins.extra = cheapest_insertion(start_, route_, v, d_, ins.pos);
      return;
    }
    if (!was_append && ins.pos > pos_) ++ins.pos;  // the same edge, one place later
    const std::size_t append_pos = route_.size();
    if (was_append) ins.pos = append_pos;  // still the append (the last node did not change)
    // The lexicographic order (extra, append before any edge, then earlier edges first) is the one
    // cheapest_insertion's scan produces; offer the new options under it.
    auto offer = [&](double e, std::size_t pos) {
      const bool kept_append = ins.pos == append_pos, offered_append = pos == append_pos;
      if (e < ins.extra || (e == ins.extra && !kept_append && (offered_append || pos < ins.pos)))
        ins.extra = e, ins.pos = pos;
    };
    const double node_v = d_(node_, v);
    offer(d_(prev_, v) + node_v - prev_node_, pos_);  // the new edge (prev, node)
    if (has_next_)
      offer(node_v + d_(next_, v) - node_next_, pos_ + 1);  // the new edge (node, next)
    else
      offer(node_v, append_pos);  // node was appended: the new end of the path
  }

 private:
  int start_;
  const std::vector<int>& route_;
  int node_;
  std::size_t pos_, old_size_;
  const D& d_;
  int prev_ = -1, next_ = -1;
  bool has_next_ = false;
  double prev_node_ = 0, node_next_ = 0;
};

/// What a 2-opt run did: whether it stopped because no move improved the route (rather than at its
/// pass limit), and whether it reversed anything.
struct TwoOptRun {
  bool converged = true;
  bool reversed = false;
};

/// The edges of `route` that are not edges of `old_route` (open paths from the same start), in
/// increasing order, into `fresh`: edge e (e < size) leads into route[e] from route[e − 1] (from the
/// start for e = 0); edge size is the free end, new when the last node is not old_route's last. What
/// two_opt needs after a route was changed from one it had left converged. False (and no list) when the
/// nodes the two routes share are not in the same order in both: a move of the new route that removes
/// two old edges is then not always a move of the old one.
/// `place(node)` gives a node's index in old_route, or −1.
template <class Place>
bool new_edges(const std::vector<int>& old_route, const std::vector<int>& route, const Place& place,
               std::vector<std::size_t>& fresh) {
  fresh.clear();
  long prev = -1, last_old = -1;  // prev: the place of route[e − 1] (−1: new, or the start)
  for (std::size_t e = 0; e < route.size(); ++e) {
    const long here = place(route[e]);
    if (here >= 0) {
      if (here <= last_old) return false;
      last_old = here;
    }
    if (here < 0 || (e == 0 ? here != 0 : prev < 0 || here != prev + 1)) fresh.push_back(e);
    prev = here;
  }
  if (route.empty() || old_route.empty() || route.back() != old_route.back()) fresh.push_back(route.size());
  return true;
}

/// How much reversing route[i..j] (i < j) changes the open path's length, `before` being the node ahead of
/// route[i] (the start for i = 0): edges (before, r_i) and (r_j, after) become (before, r_j) and
/// (r_i, after). Its operands are the four end nodes only.
template <class D>
double two_opt_delta(int before, const std::vector<int>& route, std::size_t i, std::size_t j, const D& d) {
  double delta = d(before, route[j]) - d(before, route[i]);
  if (j + 1 < route.size()) delta += d(route[i], route[j + 1]) - d(route[j], route[j + 1]);
  return delta;
}

/// Improves the route in place by 2-opt moves (segment reversals) until none shortens it; the start
/// stays fixed and the end is free. Returns the new length.
///
/// With `fresh` (new_edges): the route was changed from one that an earlier run left converged, and
/// `fresh` lists its new edges. A move's gain depends only on the two edges it removes and their four
/// end nodes, so a move that removes no new edge was a move of the earlier route, which none improved:
/// the first pass tries only the moves that remove a new edge, until one improves, and then everything
/// as before. The same moves in the same order as a full run, so the same route bit for bit, in O(n)
/// instead of O(n²) when a change leaves nothing to improve. `run` says how the run ended.
template <class D>
double two_opt(int start, std::vector<int>& route, const D& d, const std::vector<std::size_t>* fresh, TwoOptRun& run) {
  const std::size_t n = route.size();
  bool sparse = fresh != nullptr;
  run.reversed = false;
  bool improved = n >= 2;
  int passes = 0;
  // Move (i, j), i < j: reverse route[i..j], removing edge i and edge j + 1 (edge n: the free end).
  const auto try_move = [&](int before, std::size_t i, std::size_t j) {
    if (two_opt_delta(before, route, i, j, d) < -1e-9) {
      std::reverse(route.begin() + static_cast<long>(i), route.begin() + static_cast<long>(j) + 1);
      improved = true, run.reversed = true, sparse = false;
    }
  };
  while (improved && passes++ < 100) {
    improved = false;
    for (std::size_t i = 0; i + 1 < n; ++i) {
      const int before = i == 0 ? start : route[i - 1];
      if (!sparse || std::find(fresh->begin(), fresh->end(), i) != fresh->end()) {
        for (std::size_t j = i + 1; j < n; ++j) try_move(before, i, j);
        continue;
      }
      // Edge i is old: only the moves whose second edge j + 1 is new, until one improves.
      for (std::size_t f : *fresh) {
        if (f < i + 2) continue;
        try_move(before, i, f - 1);
        if (!sparse) {
          for (std::size_t j = f; j < n; ++j) try_move(before, i, j);
          break;
        }
      }
    }
  }
  run.converged = !improved;
  return path_length(start, route, d);
}

/// 2-opt after route[inserted] was put into a route that an earlier run left converged
/// (`run.converged` on entry; otherwise a full run): its new edges are `inserted` and the next.
template <class D>
double two_opt(int start, std::vector<int>& route, const D& d, std::size_t inserted, TwoOptRun& run) {
  if (!run.converged || inserted >= route.size()) return two_opt(start, route, d, nullptr, run);
  const std::vector<std::size_t> fresh = {inserted, inserted + 1};
  return two_opt(start, route, d, &fresh, run);
}

template <class D>
double two_opt(int start, std::vector<int>& route, const D& d) {
  TwoOptRun run;
  return two_opt(start, route, d, nullptr, run);
}

/// Whether no 2-opt move improves the route (what a converged run leaves), without changing it.
template <class D>
bool two_opt_converged(int start, const std::vector<int>& route, const D& d) {
  const std::size_t n = route.size();
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const int before = i == 0 ? start : route[i - 1];
    for (std::size_t j = i + 1; j < n; ++j)
      if (two_opt_delta(before, route, i, j, d) < -1e-9) return false;
  }
  return true;
}

/// Cheapest-insertion tour of `nodes` (in the given order of insertion) improved by 2-opt.
template <class D>
std::vector<int> approximate_path(int start, const std::vector<int>& nodes, const D& d) {
  std::vector<int> route;
  for (int n : nodes) {
    std::size_t pos;
    cheapest_insertion(start, route, n, d, pos);
    route.insert(route.begin() + static_cast<long>(pos), n);
  }
  two_opt(start, route, d);
  return route;
}

/// Exact shortest open path from `start` through all `nodes` by enumeration (tests only; n ≤ 9).
template <class D>
double brute_force_path_length(int start, std::vector<int> nodes, const D& d) {
  std::sort(nodes.begin(), nodes.end());
  double best = std::numeric_limits<double>::infinity();
  do best = std::min(best, path_length(start, nodes, d));
  while (std::next_permutation(nodes.begin(), nodes.end()));
  return best;
}

}  // namespace explore
