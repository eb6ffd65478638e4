#pragma once
// Comparisons that respect how the instances were drawn: several node sets share a world, so their
// episodes are not independent. Differences are paired on the same instances and their confidence
// intervals treat the world as the unit (docs/CONFIG.md, "Paired comparisons").
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "explore/core/stats.h"
#include "explore/eval/evaluate.h"

namespace explore {

/// Mean of (a − b) over the same instances with its 95% CI. unit = "world": the mean difference of each
/// world (over its node sets), then Student t with (worlds − 1) degrees of freedom. With a single world
/// there is nothing to spread over, so the CI is over instances and unit = "instance".
struct PairedDifference {
  MeanCI difference;
  std::string unit;  ///< "world" or "instance"
  int units = 0;     ///< worlds (or instances) behind the interval
};

/// "world" when the instances come from two worlds or more, else "instance": the unit of the CIs here.
std::string clustering_unit(const std::vector<std::size_t>& world_of_instance);

PairedDifference paired_difference(const std::vector<double>& a, const std::vector<double>& b,
                                   const std::vector<std::size_t>& world_of_instance);

/// Resampling units (worlds, or instances of a single world) a gap share needs: with 3 worlds a
/// bootstrap has 10 distinct resamples, and its percentile interval means nothing.
constexpr int kMinGapShareUnits = 10;

/// share = (learned − best heuristic) / (reference − best heuristic) of the final rewards, with a 95%
/// percentile CI from a bootstrap over worlds (over instances with one world), `resamples` draws from
/// `seed`. `defined` is false (and `why` says so) with fewer than kMinGapShareUnits units, or when the
/// paired 95% CI of reference − best heuristic does not lie above 0: the share then means nothing. A
/// CI bound is unbounded (`low_unbounded`, `high_unbounded`) when more than 2.5% of the resamples have
/// no gap to divide by.
struct GapShare {
  bool defined = false;
  std::string why;
  double share = 0.0, low = 0.0, high = 0.0;
  bool low_unbounded = false, high_unbounded = false;
  std::string unit;
  int units = 0;
};

GapShare gap_share(const std::vector<double>& learned, const std::vector<double>& best_heuristic,
                   const std::vector<double>& reference, const std::vector<std::size_t>& world_of_instance,
                   std::uint64_t seed, int resamples = 2000);

/// Per-instance final rewards of a policy evaluation.
std::vector<double> final_rewards(const PolicyEvaluation& policy);

/// The instances' world indices (for the clustering above).
std::vector<std::size_t> instance_worlds(const Evaluation& eval);

/// The heuristic (Isler et al.'s six metrics) with the highest mean final reward, or nullopt if the
/// evaluation has none.
std::optional<std::size_t> best_heuristic(const Evaluation& eval);

}  // namespace explore
