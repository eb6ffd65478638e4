#pragma once
// Open travelling-salesman paths from a fixed start: the route-cost model of the oracle.
#include <functional>
#include <vector>

namespace explore {

/// Distance between two node indices.
using DistanceFn = std::function<double(int, int)>;

/// Length of the open path start → route[0] → route[1] → ...
double path_length(int start, const std::vector<int>& route, const DistanceFn& d);

/// Cheapest insertion of `node` into the open path from `start`: returns the extra length and sets
/// `position` (the index in `route` before which it goes; route.size() = append at the end).
double cheapest_insertion(int start, const std::vector<int>& route, int node, const DistanceFn& d, std::size_t& position);

/// Improves the route in place by 2-opt moves (segment reversals) until none shortens it; the start
/// stays fixed and the end is free. Returns the new length.
double two_opt(int start, std::vector<int>& route, const DistanceFn& d);

/// Cheapest-insertion tour of `nodes` (in the given order of insertion) improved by 2-opt.
std::vector<int> approximate_path(int start, const std::vector<int>& nodes, const DistanceFn& d);

/// Exact shortest open path from `start` through all `nodes` by enumeration (tests only; n ≤ 9).
double brute_force_path_length(int start, std::vector<int> nodes, const DistanceFn& d);

}  // namespace explore
