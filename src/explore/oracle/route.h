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

/// Improves the route in place by 2-opt moves (segment reversals) until none shortens it; the start
/// stays fixed and the end is free. Returns the new length.
template <class D>
double two_opt(int start, std::vector<int>& route, const D& d) {
  const std::size_t n = route.size();
  bool improved = n >= 2;
  int passes = 0;
  while (improved && passes++ < 100) {
    improved = false;
    for (std::size_t i = 0; i + 1 < n; ++i) {
      const int before = i == 0 ? start : route[i - 1];
      for (std::size_t j = i + 1; j < n; ++j) {
        // Reverse route[i..j]: edges (before, r_i) and (r_j, after) become (before, r_j) and (r_i, after).
        double delta = d(before, route[j]) - d(before, route[i]);
        if (j + 1 < n) delta += d(route[i], route[j + 1]) - d(route[j], route[j + 1]);
        if (delta < -1e-9) {
          std::reverse(route.begin() + static_cast<long>(i), route.begin() + static_cast<long>(j) + 1);
          improved = true;
        }
      }
    }
  }
  return path_length(start, route, d);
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
