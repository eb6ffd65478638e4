#pragma once
// Information-gain metrics of a candidate view on the current belief: the six of Isler, Sabzevari,
// Delmerico & Scaramuzza (ICRA 2016) and every other registered metric (gain/metric_list.h). One walk
// along each ray feeds them all.
#include <array>
#include <string>

#include "explore/belief.h"
#include "explore/gain/metric_list.h"
#include "explore/sensor/node_view.h"

namespace explore {

/// The six metrics of Isler et al., the first six of the registry (other metrics have an index, not a
/// name in code: metric_index()).
enum class Metric : int {
  AverageEntropy = 0,
  OcclusionAware,
  UnobservedVoxel,
  RearSideVoxel,
  RearSideEntropy,
  ProximityCount,
};
/// Registered metrics (gain/metric_list.h): the length of a GainVector.
constexpr int kMetricCount = RegisteredMetrics::size;

/// How many registered metrics are learned-policy features (kFeature), and the GainVector index of the
/// k-th of them.
template <class... M>
constexpr int feature_metric_count(MetricList<M...>) {
  return (0 + ... + (M::kFeature ? 1 : 0));
}
constexpr int kFeatureMetricCount = feature_metric_count(RegisteredMetrics{});
int feature_metric_index(int k);

/// Policy-style name of a metric: "average_entropy", "occlusion_aware", ...
const char* metric_name(Metric m);
const char* metric_name(int index);
/// Parses a metric name; returns false if unknown.
bool parse_metric(const std::string& name, Metric& out);
/// Whether metric `index` is one of the learned policy's features (kFeature).
bool metric_is_feature(int index);
/// Whether the heuristic of metric `index` is in the default `policies` list (kDefaultPolicy).
bool metric_in_default_policies(int index);

using GainVector = std::array<double, kMetricCount>;

/// Evaluates every registered metric for one candidate view. Along each ray, with P_v(x) = ∏_{cells y
/// before x} (1 − p(y)) (the paper's visibility; the reference code's product of p is a known bug), H
/// the binary entropy and classes from the belief thresholds, a ray walks its cells until it enters an
/// occupied cell (which is included) or ends. The six of Isler et al.:
///  - average_entropy:   Σ H / number of cells, over every cell of every ray;
///  - occlusion_aware:   Σ P_v · H over every cell;
///  - unobserved_voxel:  Σ P_v · H over unknown cells;
///  - rear_side_voxel:   number of rays that end in an occupied cell entered from an unknown cell;
///  - rear_side_entropy: for those rays, Σ P_v · H over the unknown run just before the occupied cell
///                       plus the occupied cell's own P_v · H;
///  - proximity_count:   Σ over unknown cells of their proximity weight (cells just behind observed
///                       surfaces weigh most; see EvidenceGrid::proximity).
/// and unknown_count (gain/unknown_count.h): the unknown cells the rays reach. Cost: O(cells walked),
/// no allocation.
GainVector evaluate_gain(const EvidenceGrid& belief, const NodeView& view);

/// evaluate_gain(belief, view)[metric], bit for bit, from a walk that computes that metric only (a
/// heuristic's decision needs one): average_entropy, for one, needs no visibility product.
double evaluate_metric(const EvidenceGrid& belief, const NodeView& view, int metric);

/// Whether the walks run their AVX2 form on this processor (info_gain.cpp; the same values either way).
bool gain_walk_uses_avx2();

}  // namespace explore
