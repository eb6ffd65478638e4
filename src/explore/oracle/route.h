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
