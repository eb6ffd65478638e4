#pragma once
// The one walk along a view's rays that feeds every information-gain metric (gain/metric.h).
#include <algorithm>
#include <array>
#include <cstdint>

#include "explore/belief/evidence_grid.h"
#include "explore/gain/metric.h"
#include "explore/gain/metric_list.h"
#include "explore/sensor/node_view.h"

namespace explore {

/// The fused walk over the metrics M...: every metric sees every cell through inline calls (fold
/// expressions), so the compiled loop is the hand-fused one. evaluate_gain runs it with the whole
/// registry; bench/bench_gain.cpp measures it against a hand-fused loop of the same six metrics.
namespace detail {

/// The walk itself. Each metric is a parameter of its own (not a member of one tuple), so that the
/// compiler keeps every accumulator in a register: with one std::tuple of them, GCC 12 left them in
/// memory and the 3D walk ran 1.6 times slower (BM_Gain3d50).
template <class... M>
std::array<double, sizeof...(M)> walk(const EvidenceGrid& belief, const NodeView& view, M... m) {
  const CellBelief* cells = belief.cells().data();
  const std::uint8_t* proximity = belief.proximity().data();
  const float free_below = belief.free_below(), occupied_above = belief.occupied_above();
  long walked = 0;
  const std::size_t rays = view.ray_count();
  const std::size_t last = view.cells.empty() ? 0 : view.cells.size() - 1;
  for (std::size_t r = 0; r < rays; ++r) {
    (m.begin_ray(), ...);
    double visibility = 1.0;
    const std::uint32_t begin = view.ray_begin[r], end = view.ray_begin[r + 1];
    std::uint32_t i = begin;
    for (; i < end; ++i) {
      const std::uint32_t c = view.cells[i];
      // The belief record of a cell a few steps ahead: the walk jumps through the grid (a 3D ray
      // crosses its layers), and its next addresses are known from the index list long before use.
      __builtin_prefetch(&cells[view.cells[std::min<std::size_t>(i + 24, last)]]);
      const float p = cells[c].p;
      RayCell cell{p, cells[c].entropy, visibility * cells[c].entropy, false, proximity[c]};
      (m.any(cell), ...);
      if (p > occupied_above) {
        (m.occupied(cell), ...);
        ++i;  // the occupied cell counts
        break;
      }
      cell.unknown = p >= free_below;
      (m.open(cell), ...);
      visibility *= 1.0 - p;
    }
    walked += i - begin;  // cells walked on this ray
  }
  return {m.value(walked)...};
}

}  // namespace detail

template <class... M>
std::array<double, sizeof...(M)> fused_walk(const EvidenceGrid& belief, const NodeView& view, MetricList<M...>) {
  return detail::walk(belief, view, M{}...);
}

}  // namespace explore
