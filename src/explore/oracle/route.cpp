#include "explore/oracle/route.h"

#include <algorithm>
#include <limits>

namespace explore {

double path_length(int start, const std::vector<int>& route, const DistanceFn& d) {
  double len = 0;
  int prev = start;
  for (int n : route) {
    len += d(prev, n);
    prev = n;
  }
  return len;
}

double cheapest_insertion(int start, const std::vector<int>& route, int node, const DistanceFn& d,
                          std::size_t& position) {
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

double two_opt(int start, std::vector<int>& route, const DistanceFn& d) {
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

std::vector<int> approximate_path(int start, const std::vector<int>& nodes, const DistanceFn& d) {
  std::vector<int> route;
  for (int n : nodes) {
    std::size_t pos;
    cheapest_insertion(start, route, n, d, pos);
    route.insert(route.begin() + static_cast<long>(pos), n);
  }
  two_opt(start, route, d);
  return route;
}

double brute_force_path_length(int start, std::vector<int> nodes, const DistanceFn& d) {
  std::sort(nodes.begin(), nodes.end());
  double best = std::numeric_limits<double>::infinity();
  do best = std::min(best, path_length(start, nodes, d));
  while (std::next_permutation(nodes.begin(), nodes.end()));
  return best;
}

}  // namespace explore
