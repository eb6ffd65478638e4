#pragma once
// The six volumetric information-gain metrics of Isler, Sabzevari, Delmerico & Scaramuzza (ICRA 2016),
// evaluated for a candidate view on the current belief. One walk along each ray feeds all six.
#include <array>
#include <string>

#include "explore/belief/evidence_grid.h"
#include "explore/sensor/node_view.h"

namespace explore {

enum class Metric : int {
  AverageEntropy = 0,
  OcclusionAware,
  UnobservedVoxel,
  RearSideVoxel,
  RearSideEntropy,
  ProximityCount,
};
constexpr int kMetricCount = 6;

/// Policy-style name of a metric: "average_entropy", "occlusion_aware", ...
const char* metric_name(Metric m);
/// Parses a metric name; returns false if unknown.
bool parse_metric(const std::string& name, Metric& out);

using GainVector = std::array<double, kMetricCount>;

/// Evaluates every metric for one candidate view. Along each ray, with P_v(x) = ∏_{cells y before x}
/// (1 − p(y)) (the paper's visibility; the reference code's product of p is a known bug), H the binary
/// entropy and classes from the belief thresholds, a ray walks its cells until it enters an occupied
/// cell (which is included) or ends:
///  - average_entropy:   Σ H / number of cells, over every cell of every ray;
///  - occlusion_aware:   Σ P_v · H over every cell;
///  - unobserved_voxel:  Σ P_v · H over unknown cells;
///  - rear_side_voxel:   number of rays that end in an occupied cell entered from an unknown cell;
///  - rear_side_entropy: for those rays, Σ P_v · H over the unknown run just before the occupied cell
///                       plus the occupied cell's own P_v · H;
///  - proximity_count:   Σ over unknown cells of their proximity weight (cells just behind observed
///                       surfaces weigh most; see EvidenceGrid::proximity).
/// Cost: O(cells walked), no allocation.
GainVector evaluate_gain(const EvidenceGrid& belief, const NodeView& view);

}  // namespace explore
