#pragma once
// The 16 features ExpLOre's regressor sees for a (state, belief, candidate) triple.
#include <array>
#include <vector>

#include "explore/episode/episode.h"
#include "explore/gain/info_gain.h"

namespace explore {

/// The registered metrics with kFeature (gain/metric_list.h), then ten features of geometry and time.
constexpr int kFeatureCount = kFeatureMetricCount + 10;
using FeatureVector = std::array<float, kFeatureCount>;

/// Feature names, in order (documented in docs/LEARNING.md), with the numbers of today's registry
/// (the six metrics of Isler et al. are the feature metrics):
///  0-5  the feature metrics of the candidate on the current belief ("ig_" + name), each divided by its
///       maximum over the feasible candidates at this step (0 if that maximum is 0);
///  6    distance to the candidate / the largest such distance among the feasible candidates;
///  7    distance to the candidate / min(remaining budget, budget scale S);
///  8-9  cos and sin of the candidate's bearing relative to the current heading (relative translation);
///  10-11 cos and sin of the heading change (relative rotation);
///  12   distance travelled / S;  13  min(remaining budget, S) / S;  14  time step t / T;
///  15   unobserved_voxel / (rays · ln 2), the absolute amount of visible unknown space.
/// S = min(B, T · map diagonal), so the features stay finite with B = ∞.
const char* feature_name(int i);

/// Features of every candidate in `feasible` at the episode's current state (one belief walk each).
std::vector<FeatureVector> compute_features(const Episode& episode, const std::vector<int>& feasible);

}  // namespace explore
