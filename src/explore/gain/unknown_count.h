#pragma once
// unknown_count: the number of unknown cells the rays reach before an occupied one, unweighted by
// visibility or entropy. It is the volumetric gain of the receding-horizon next-best-view planner of
// Bircher et al. (ICRA 2016), one of the most used gains in robot exploration. It is a heuristic here,
// not a feature of the learned policy (whose feature list is fixed: docs/LEARNING.md), and it is left
// out of the default `policies` list, which stays the paper's comparison set.
#include "explore/gain/metric.h"

namespace explore::metrics {

struct UnknownCount {
  static constexpr const char* kName = "unknown_count";
  static constexpr bool kFeature = false, kDefaultPolicy = false;
  long count = 0;
  void begin_ray() {}
  void any(const RayCell&) {}
  void open(const RayCell& c) { count += c.free + 1; }
  void occupied(const RayCell&) {}
  double value(long) const { return static_cast<double>(count); }
};

}  // namespace explore::metrics
