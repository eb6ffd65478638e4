#pragma once
// Isler et al.'s six metrics in one hand-written fused loop: the form evaluate_gain had before the
// metrics became plug-ins (gain/metric_list.h), reading the rays as the plug-in walk does. Kept as the
// reference that the plug-in walk must equal bit for bit (tests/info_gain_test.cpp) and match in speed
// (bench/bench_gain.cpp, BM_FusedWalk*).
#include <algorithm>
#include <array>
#include <cstdint>

#include "explore/belief.h"
#include "explore/sensor/node_view.h"

namespace explore_reference {

using explore::CellBelief;
using explore::EvidenceGrid;
using explore::NodeView;
using explore::RayCells;

template <class Rays>
std::array<double, 6> hand_fused_six(const EvidenceGrid& belief, const NodeView& view, const Rays rays) {
  const CellBelief* cells = belief.cells().data();
  const std::uint8_t* proximity = belief.proximity().data();
  const float free_below = belief.free_below(), occupied_above = belief.occupied_above();
  double entropy_sum = 0, occlusion = 0, unobserved = 0, rear_entropy = 0, proximity_sum = 0;
  long cell_count = 0, rear_rays = 0;
  const std::size_t ray_count = view.ray_count();
  for (std::size_t r = 0; r < ray_count; ++r) {
    double visibility = 1.0, unknown_run = 0.0;
    bool previous_unknown = false;
    const std::uint32_t begin = view.ray_begin(r), end = view.ray_end(r);
    // The belief record of a cell a few steps ahead: the walk jumps through the grid (a 3D ray
    // crosses its layers), and its next cells are known from the ray long before use.
    std::uint32_t next = rays.first(r), lead = rays.lead(r);
    std::uint32_t i = begin;
    for (; i < end; ++i) {
      const std::uint32_t c = next;
      next = rays.next(c, i + 1);
      if (i + RayCells::kLead + 1 < end) {  // the lead cell is i + kLead: step it on
        lead = rays.next(lead, i + RayCells::kLead + 1);
        __builtin_prefetch(&cells[lead]);
      }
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

inline std::array<double, 6> hand_fused_six(const EvidenceGrid& belief, const NodeView& view) {
  return view.cells.visit([&](const auto& rays) { return hand_fused_six(belief, view, rays); });
}

}  // namespace explore_reference
