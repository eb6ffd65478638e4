#pragma once
// The metric registry: every information-gain metric, in the order of GainVector. Adding a metric is
// one header (gain/metric.h says what it implements) and one entry here; its heuristic policy, its
// name and, where kFeature is set, its learned-policy feature follow from this list. The first six are
// Isler et al.'s, in the order of explore::Metric.
#include "explore/gain/isler_metrics.h"
#include "explore/gain/unknown_count.h"

namespace explore {

template <class... M>
struct MetricList {
  static constexpr int size = sizeof...(M);
};

using RegisteredMetrics =
    MetricList<metrics::AverageEntropy, metrics::OcclusionAware, metrics::UnobservedVoxel, metrics::RearSideVoxel,
               metrics::RearSideEntropy, metrics::ProximityCount, metrics::UnknownCount>;

}  // namespace explore
