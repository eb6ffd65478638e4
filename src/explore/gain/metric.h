#pragma once
// The plug-in contract of an information-gain metric. Every registered metric (gain/metric_list.h)
// is fed by one fused walk along each ray of a view (evaluate_gain in info_gain.cpp): the walk visits
// a ray's cells in order until it enters a cell the belief holds occupied (which is included) or the
// ray ends, and shows each cell to every metric through inline calls, so a metric costs only its own
// arithmetic. A metric is a struct with
//   static constexpr const char* kName;   the metric's and its heuristic policy's name
//   static constexpr bool kFeature;       one of the learned policy's features (learn/features.h)
//   static constexpr bool kDefaultPolicy; its heuristic is in the default `policies` list
//   void begin_ray();                     before the first cell of each ray
//   void any(const RayCell&);             every walked cell, the occupied one included
//   void open(const RayCell&);            a cell that is not occupied (free or unknown)
//   void occupied(const RayCell&);        the occupied cell that ends the ray
//   double value(long walked) const;      the metric after all rays (walked: cells walked in total)
// and is default-constructible (one fresh object per view).
#include <cstdint>

namespace explore {

/// One cell of a ray walk as a metric sees it. `unknown` is set for open cells only.
struct RayCell {
  float p;                  ///< occupancy probability
  float entropy;            ///< binary entropy H(p), nats
  double weighted;          ///< P_v · H, with P_v = ∏ (1 − p) over the ray's cells before this one
  bool unknown;             ///< free_below ≤ p ≤ occupied_above (open cells only)
  std::uint8_t proximity;   ///< EvidenceGrid::proximity() of the cell
};

}  // namespace explore
