#pragma once
// The one walk along a view's rays that feeds every information-gain metric (gain/metric.h).
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>

#include "explore/belief.h"
#include "explore/gain/metric.h"
#include "explore/gain/metric_list.h"
#include "explore/sensor/node_view.h"

namespace explore {

/// The fused walk over the metrics M...: every metric sees every cell through inline calls (fold
/// expressions), so the compiled loop is the hand-fused one. evaluate_gain runs it with the whole
/// registry; bench/bench_gain.cpp measures it against a hand-fused loop of the same six metrics.
namespace detail {

/// The walk itself, over the rays in one of their forms (RayCells::visit). Each metric is a parameter
/// of its own (not a member of one tuple), so that the compiler keeps every accumulator in a register:
/// with one std::tuple of them, GCC 12 left them in memory and the 3D walk ran 1.6 times slower
/// (BM_Gain3d50).
template <bool kPrefetch, class Rays, class... M>
std::array<double, sizeof...(M)> walk(const EvidenceGrid& belief, const NodeView& view, const Rays rays, M... m) {
  const CellBelief* cells = belief.cells().data();
  const std::uint8_t* proximity = belief.proximity().data();
  // The thresholds' bits: p and the thresholds are non-negative floats, which compare as their bit
  // patterns do (gain/metric.h, free_mask), so both tests of a cell's class are integer operations.
  std::uint32_t free_below_bits, occupied_above_bits;
  const float free_below = belief.free_below(), occupied_above = belief.occupied_above();
  std::memcpy(&free_below_bits, &free_below, sizeof free_below_bits);
  std::memcpy(&occupied_above_bits, &occupied_above, sizeof occupied_above_bits);
  long walked = 0;
  const std::size_t ray_count = view.ray_count();
  for (std::size_t r = 0; r < ray_count; ++r) {
    (m.begin_ray(), ...);
    double visibility = 1.0;
    const std::uint32_t begin = view.ray_begin(r), end = view.ray_end(r);
    // The belief record of a cell a few steps ahead: the walk jumps through the grid (a 3D ray crosses
    // its layers), and its next cells are known from the ray long before use. A lead cursor runs
    // RayCells::kLead cells ahead; it starts on the cell the rays store for it, so it is not stepped
    // there from the ray's first cell. Its position is the walk's plus kLead, not a variable of its
    // own: with one, GCC spilled the code pointer and the 3D walk ran slower. It steps on without a
    // check (RayCells::kSpare): past the ray's last cell it prefetches meaningless cells, which costs
    // less than the check did (the check's register made GCC keep a sum in memory).
    std::uint32_t next = rays.first(r), lead = rays.lead(r);
    std::uint32_t i = begin;
    for (; i < end; ++i) {
      const std::uint32_t c = next;
      next = rays.next(c, i + 1);
      if (kPrefetch) {  // the lead cell is i + kLead: step it on
        lead = rays.next(lead, i + RayCells::kLead + 1);
        __builtin_prefetch(&cells[lead]);
      }
      const float p = cells[c].p;
      std::uint32_t p_bits;
      std::memcpy(&p_bits, &p, sizeof p_bits);
      RayCell cell{p, cells[c].entropy, visibility * cells[c].entropy, 0, {}, proximity[c]};
      (m.any(cell), ...);
      if (p_bits > occupied_above_bits) {  // p > occupied_above (the bits of non-negative floats)
        (m.occupied(cell), ...);
        ++i;  // the occupied cell counts
        break;
      }
      // The class, as a mask (gain/metric.h, "The class").
      cell.free = free_mask(p_bits, free_below_bits);
      cell.free_double = double_mask(cell.free);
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
  return view.cells.visit([&](const auto& rays) {
    return belief.geometry().volumetric() ? detail::walk<true>(belief, view, rays, M{}...)
                                          : detail::walk<false>(belief, view, rays, M{}...);
  });
}

}  // namespace explore
