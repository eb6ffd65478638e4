#pragma once
// The features ExpLOre's regressor can see for a (state, belief, candidate) triple. Every one is a ratio
// of lengths, gains or counts, so it means the same at any resolution and map size, except
// unknown_visible_abs (kept for the models trained on it).
#include <array>
#include <string>
#include <vector>

#include "explore/episode/episode.h"
#include "explore/gain/info_gain.h"

namespace explore {

/// The registered metrics with kFeature (gain/metric_list.h), then ten features of geometry and time,
/// then four that look beyond the candidate's own fan, then four of the way there and the frontier.
constexpr int kFeatureCount = kFeatureMetricCount + 18;
/// The features of the builds before the last four: a model that sees none of those is trained, saved
/// and read with this many inputs, so that it and its file are those of the earlier builds.
constexpr int kFeatureCountBeforeRoutes = kFeatureMetricCount + 14;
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
///  15   unobserved_voxel / (rays · ln 2), the visible unknown space in cells per ray (depends on the
///       resolution: a ray crosses twice the cells at half the cell size);
///  16   unobserved_voxel / (cells of the view's rays · ln 2): the share of the fan that is unknown;
///  17   nearby_gain_share: the unobserved_voxel gain of the feasible candidates whose view boxes overlap
///       the candidate's (itself included) / that of all feasible candidates: how much of what is left
///       to see lies around it (an option value);
///  18   nearby_count_share: the share of the feasible candidates with such an overlapping view;
///  19   gain_rate_rel: (feature 2) / (feature 6 + 0.1), divided by its maximum over the feasible
///       candidates: gain per distance, the heuristics' trade-off, without their λ;
///  20   route_detour: the travel cost to the candidate / its straight-line distance (1 in straight-line
///       travel; a route on the belief or the floor plan around walls is longer);
///  21   route_unknown_share: the share of the cells on the way that the belief has never measured
///       (Episode::unknown_route_shares: the belief route with travel.known: belief, else the straight
///       segment): the risk of a detour behind walls not yet seen;
///  22   frontier_distance: straight-line metres from the candidate to the nearest frontier cell (a free
///       cell beside unknown ones, find_frontiers from the robot, no minimum size) / S, at most 1; 1 when
///       no frontier is left;
///  23   frontier_faced: the frontier cells on the candidate's rays before each ray meets a cell the
///       belief holds occupied, per ray: how much of the frontier the view faces.
/// S = min(B, T · map diagonal), so the features stay finite with B = ∞.
const char* feature_name(int i);
/// The index of the feature named `name`, or -1.
int feature_index(const std::string& name);

/// Which features a model sees: the others are held at 0 in training and prediction, so no tree splits
/// on them (train.features; docs/LEARNING.md, "Features").
struct FeatureMask;
/// The regressor's inputs for a model that sees `mask`: the first kFeatureCountBeforeRoutes features
/// unless it sees one of the later ones, then all of them.
int feature_width(const FeatureMask& mask);

struct FeatureMask {
  std::array<bool, kFeatureCount> on{};
  /// The features of the builds before features 16-19 existed: 0-15.
  static FeatureMask legacy16();
  static FeatureMask all();
  /// Throws InputError "<field>: unknown feature 'x' (known: ...)" for a name that is not a feature.
  static FeatureMask from_names(const std::vector<std::string>& names, const std::string& field);
  std::vector<std::string> names() const;
  /// Sets the features that are off to 0.
  void apply(FeatureVector& f) const {
    for (int i = 0; i < kFeatureCount; ++i)
      if (!on[static_cast<std::size_t>(i)]) f[static_cast<std::size_t>(i)] = 0.0f;
  }
  bool operator==(const FeatureMask& o) const { return on == o.on; }
};

/// Features of every candidate in `feasible` at the episode's current state (one belief walk each).
/// Features 17-19 compare every pair of candidates, 21 costs a search of the belief (with belief
/// travel), 22-23 a frontier search; each is left at 0 unless `needed` asks for it.
std::vector<FeatureVector> compute_features(const Episode& episode, const std::vector<int>& feasible,
                                            const FeatureMask& needed = FeatureMask::all());

}  // namespace explore
