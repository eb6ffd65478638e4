#include "explore/eval/paired.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <numeric>
#include <string>

#include "explore/core/rng.h"
#include "explore/gain/info_gain.h"

namespace explore {

namespace {

/// The instances of each cluster (a world, or each instance alone when there is one world), in
/// world order; `unit` says which.
std::vector<std::vector<std::size_t>> clusters(const std::vector<std::size_t>& world_of_instance, std::string& unit) {
  std::map<std::size_t, std::vector<std::size_t>> by_world;
  for (std::size_t i = 0; i < world_of_instance.size(); ++i) by_world[world_of_instance[i]].push_back(i);
  std::vector<std::vector<std::size_t>> out;
  unit = clustering_unit(world_of_instance);
  if (unit == "world") {
    for (auto& [w, members] : by_world) out.push_back(std::move(members));
  } else {
    for (std::size_t i = 0; i < world_of_instance.size(); ++i) out.push_back({i});
  }
  return out;
}

double mean_over(const std::vector<double>& x, const std::vector<std::size_t>& members) {
  double s = 0;
  for (std::size_t i : members) s += x[i];
  return s / static_cast<double>(members.size());
}

}  // namespace

std::string clustering_unit(const std::vector<std::size_t>& world_of_instance) {
  for (std::size_t w : world_of_instance)
    if (w != world_of_instance.front()) return "world";
  return "instance";
}

PairedDifference paired_difference(const std::vector<double>& a, const std::vector<double>& b,
                                   const std::vector<std::size_t>& world_of_instance) {
  PairedDifference out;
  std::vector<double> diff(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) diff[i] = a[i] - b[i];
  const auto groups = clusters(world_of_instance, out.unit);
  std::vector<double> means;
  for (const auto& g : groups) means.push_back(mean_over(diff, g));
  out.difference = mean_ci95(means);
  // The instance mean, what the results table shows (the same as the mean of world means whenever
  // every world has the same number of node sets, as in every evaluation here).
  out.difference.mean = std::accumulate(diff.begin(), diff.end(), 0.0) / static_cast<double>(diff.size());
  out.units = static_cast<int>(groups.size());
  return out;
}

GapShare gap_share(const std::vector<double>& learned, const std::vector<double>& heuristic,
                   const std::vector<double>& reference, const std::vector<std::size_t>& world_of_instance,
                   std::uint64_t seed, int resamples) {
  GapShare out;
  const auto groups = clusters(world_of_instance, out.unit);
  out.units = static_cast<int>(groups.size());
  // Cluster sums: the share of a resample is that of the sums of the clusters it drew (the counts cancel).
  struct Sums {
    double learned = 0, heuristic = 0, reference = 0;
  };
  std::vector<Sums> sums(groups.size());
  Sums total;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    for (std::size_t i : groups[g]) {
      sums[g].learned += learned[i], sums[g].heuristic += heuristic[i], sums[g].reference += reference[i];
    }
    total.learned += sums[g].learned, total.heuristic += sums[g].heuristic, total.reference += sums[g].reference;
  }
  auto share_of = [](const Sums& s) { return (s.learned - s.heuristic) / (s.reference - s.heuristic); };
  if (out.units < kMinGapShareUnits) {
    out.why = "fewer than " + std::to_string(kMinGapShareUnits) + " " + out.unit + "s (" + std::to_string(out.units) +
              "): a bootstrap over so few has too few distinct resamples";
    return out;
  }
  if (!(total.reference > total.heuristic)) {
    out.why = "the reference is not above the best heuristic";
    return out;
  }
  const PairedDifference gap = paired_difference(reference, heuristic, world_of_instance);
  if (!(gap.difference.low > 0)) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "the paired 95%% CI of reference - best heuristic, [%+.4f, %+.4f], is not above 0",
                  gap.difference.low, gap.difference.high);
    out.why = buf;
    return out;
  }
  out.defined = true;
  out.share = share_of(total);
  Rng rng(seed);
  std::vector<double> draws;
  for (int r = 0; r < resamples; ++r) {
    Sums s;
    for (std::size_t k = 0; k < groups.size(); ++k) {
      const Sums& g = sums[rng.index(groups.size())];
      s.learned += g.learned, s.heuristic += g.heuristic, s.reference += g.reference;
    }
    if (s.reference > s.heuristic)
      draws.push_back(share_of(s));
    else  // no gap in this draw: an unbounded share
      draws.push_back(s.learned >= s.heuristic ? std::numeric_limits<double>::infinity()
                                               : -std::numeric_limits<double>::infinity());
  }
  std::sort(draws.begin(), draws.end());
  out.low = draws[static_cast<std::size_t>(0.025 * (draws.size() - 1))];
  out.high = draws[static_cast<std::size_t>(0.975 * (draws.size() - 1))];
  out.low_unbounded = std::isinf(out.low), out.high_unbounded = std::isinf(out.high);
  return out;
}

std::vector<double> final_rewards(const PolicyEvaluation& p) {
  std::vector<double> out;
  for (const auto& e : p.episodes) out.push_back(e.empty() ? 0.0 : e.back());
  return out;
}

std::vector<std::size_t> instance_worlds(const Evaluation& eval) {
  std::vector<std::size_t> out;
  for (const auto& rec : eval.instances) out.push_back(rec.world);
  return out;
}

std::optional<std::size_t> best_heuristic(const Evaluation& eval) {
  std::optional<std::size_t> best;
  for (std::size_t p = 0; p < eval.policies.size(); ++p) {
    bool heuristic = false;
    for (int m = 0; m < kMetricCount; ++m) heuristic |= eval.policies[p].name == metric_name(static_cast<Metric>(m));
    if (heuristic && (!best || eval.policies[p].final.mean > eval.policies[*best].final.mean)) best = p;
  }
  return best;
}

}  // namespace explore
