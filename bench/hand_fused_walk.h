#pragma once
// Isler et al.'s six metrics in one hand-written fused loop: the form evaluate_gain had before the
// metrics became plug-ins (gain/metric_list.h). Kept as the reference that the plug-in walk must equal
// bit for bit (tests/info_gain_test.cpp) and match in speed (bench/bench_gain.cpp, BM_FusedWalk*).
#include <algorithm>
#include <array>
#include <cstdint>

#include "explore/belief/evidence_grid.h"
#include "explore/sensor/node_view.h"

namespace explore_reference {

using explore::CellBelief;
using explore::EvidenceGrid;
using explore::NodeView;

inline std::array<double, 6> hand_fused_six(const EvidenceGrid& belief, const NodeView& view) {
  const CellBelief* cells = belief.cells().data();
  const std::uint8_t* proximity = belief.proximity().data();
  const float free_below = belief.free_below(), occupied_above = belief.occupied_above();
  double entropy_sum = 0, occlusion = 0, unobserved = 0, rear_entropy = 0, proximity_sum = 0;
  long cell_count = 0, rear_rays = 0;
  const std::size_t rays = view.ray_count();
  const std::size_t last = view.cells.empty() ? 0 : view.cells.size() - 1;
  for (std::size_t r = 0; r < rays; ++r) {
    double visibility = 1.0, unknown_run = 0.0;
    bool previous_unknown = false;
    const std::uint32_t begin = view.ray_begin[r], end = view.ray_begin[r + 1];
    std::uint32_t i = begin;
    for (; i < end; ++i) {
      const std::uint32_t c = view.cells[i];
      // The belief record of a cell a few steps ahead: the walk jumps through the grid (a 3D ray
      // crosses its layers), and its next addresses are known from the index list long before use.
      __builtin_prefetch(&cells[view.cells[std::min<std::size_t>(i + 24, last)]]);
      const float p = cells[c].p;
      const double weighted = visibility * cells[c].entropy;
      entropy_sum += cells[c].entropy;
      occlusion += weighted;
      if (p > occupied_above) {
        if (previous_unknown) {
          ++rear_rays;
          rear_entropy += unknown_run + weighted;
        }
        ++i;  // the occupied cell counts
        break;
      }
      // Unknown or free, without a branch (the class changes unpredictably along a ray). Adding +0.0
      // leaves a sum of non-negative terms bit for bit unchanged, so the values are those of the
      // branching form.
      const bool unknown = p >= free_below;
      unobserved += unknown ? weighted : 0.0;
      unknown_run = unknown ? unknown_run + weighted : 0.0;
      proximity_sum += unknown ? static_cast<double>(proximity[c]) : 0.0;
      previous_unknown = unknown;
      visibility *= 1.0 - p;
    }
    cell_count += i - begin;  // cells walked on this ray
  }
  std::array<double, 6> g;
  g[0] = cell_count > 0 ? entropy_sum / cell_count : 0.0;
  g[1] = occlusion;
  g[2] = unobserved;
  g[3] = static_cast<double>(rear_rays);
  g[4] = rear_entropy;
  g[5] = proximity_sum;
  return g;
}

}  // namespace explore_reference
