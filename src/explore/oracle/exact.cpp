#include "explore/oracle/exact.h"

#include <algorithm>
#include <chrono>
#include <functional>
#include <limits>
#include <string>
#include <unordered_map>

#include "explore/error.h"
#include "explore/oracle/coverage_sets.h"

namespace explore {

namespace {

/// Entries the dominance table may hold (about 40 bytes each); past it the search stays exact, with
/// less pruning.
constexpr std::size_t kMaxDominanceEntries = 4u << 20;

struct StateKey {
  std::uint64_t set;
  int last;
  bool operator==(const StateKey& o) const { return set == o.set && last == o.last; }
};
struct StateHash {
  std::size_t operator()(const StateKey& k) const {
    return std::hash<std::uint64_t>()(k.set * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(k.last));
  }
};

}  // namespace

ExactPlan plan_exact(const ProblemInstance& inst, const std::vector<std::uint8_t>& covered_in,
                     const std::vector<std::uint8_t>& visited, int current, double budget_left, int steps_left,
                     double time_limit_s) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  ExactPlan out;
  const auto d = [&inst](int a, int b) { return inst.distance(a, b); };
  // Candidates, most gain first (the search tries them in this order, which finds good routes early).
  std::vector<int> nodes = plan_candidates(inst, covered_in, visited, current, budget_left);
  if (static_cast<int>(nodes.size()) > kMaxExactCandidates)
    throw InputError("exact oracle: " + std::to_string(nodes.size()) + " nodes can add coverage, more than " +
                     std::to_string(kMaxExactCandidates) + ": set nodes smaller");
  std::stable_sort(nodes.begin(), nodes.end(), [&](int a, int b) {
    return newly_covered(inst, covered_in, a) > newly_covered(inst, covered_in, b);
  });
  const int m = static_cast<int>(nodes.size());
  if (m == 0 || steps_left <= 0) {
    out.proven_optimal = true;
    return out;
  }
  // Local index m is the current node. direct: the distances; reach: their shortest-path closure.
  const int k = m + 1;
  auto id = [&](int i) { return i == m ? current : nodes[static_cast<std::size_t>(i)]; };
  std::vector<double> direct(static_cast<std::size_t>(k * k)), reach;
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j) direct[static_cast<std::size_t>(i * k + j)] = i == j ? 0.0 : d(id(i), id(j));
  reach = direct;
  for (int via = 0; via < k; ++via)
    for (int i = 0; i < k; ++i)
      for (int j = 0; j < k; ++j)
        reach[static_cast<std::size_t>(i * k + j)] =
            std::min(reach[static_cast<std::size_t>(i * k + j)],
                     reach[static_cast<std::size_t>(i * k + via)] + reach[static_cast<std::size_t>(via * k + j)]);

  std::vector<std::uint8_t> covered = covered_in;
  std::vector<int> route, best_route;
  std::size_t best_gain = 0;
  std::unordered_map<StateKey, double, StateHash> shortest;  // (visited set, last) -> shortest length seen
  bool out_of_time = false;
  std::vector<std::uint32_t> newly;  // objects covered along the route, popped on the way back

  std::function<void(int, double, std::uint64_t, std::size_t)> search = [&](int last, double length, std::uint64_t set,
                                                                            std::size_t gain) {
    ++out.expanded;
    if (gain > best_gain) best_gain = gain, best_route = route;
    const int left = steps_left - static_cast<int>(route.size());
    if (left == 0 || out_of_time) return;
    if (time_limit_s > 0 && (out.expanded & 1023) == 0 &&
        std::chrono::duration<double>(Clock::now() - start).count() > time_limit_s) {
      out_of_time = true;
      return;
    }
    // Marginal gains of the nodes still in reach, and the bound from the largest `left` of them.
    std::vector<std::pair<std::size_t, int>> open;
    for (int j = 0; j < m; ++j) {
      if (set >> j & 1) continue;
      if (length + reach[static_cast<std::size_t>(last * k + j)] > budget_left) continue;
      const std::size_t g = newly_covered(inst, covered, nodes[static_cast<std::size_t>(j)]);
      if (g > 0) open.emplace_back(g, j);
    }
    std::sort(open.begin(), open.end(), [](const auto& a, const auto& b) {
      return a.first != b.first ? a.first > b.first : a.second < b.second;
    });
    std::size_t bound = gain;
    for (int i = 0; i < left && i < static_cast<int>(open.size()); ++i)
      bound += open[static_cast<std::size_t>(i)].first;
    if (bound <= best_gain) return;
    for (const auto& [g, j] : open) {
      const double next_length = length + direct[static_cast<std::size_t>(last * k + j)];
      if (next_length > budget_left) continue;  // in reach only by way of another node
      const std::uint64_t next_set = set | (std::uint64_t{1} << j);
      const StateKey key{next_set, j};
      auto it = shortest.find(key);
      if (it != shortest.end()) {
        if (it->second <= next_length) continue;
        it->second = next_length;
      } else if (shortest.size() < kMaxDominanceEntries) {
        shortest.emplace(key, next_length);
      }
      const int v = nodes[static_cast<std::size_t>(j)];
      const std::size_t mark = newly.size();
      for (std::uint32_t o : inst.object_hits[v])
        if (!covered[o]) covered[o] = 1, newly.push_back(o);
      route.push_back(v);
      search(j, next_length, next_set, gain + (newly.size() - mark));
      route.pop_back();
      for (std::size_t i = mark; i < newly.size(); ++i) covered[newly[i]] = 0;
      newly.resize(mark);
      if (out_of_time) return;
    }
  };
  search(m, 0.0, 0, 0);
  out.plan.route = best_route;
  out.plan.gain = best_gain;
  out.plan.cost = 0;
  int prev = current;
  for (int v : best_route) out.plan.cost += d(prev, v), prev = v;
  out.proven_optimal = !out_of_time;
  out.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return out;
}

}  // namespace explore
