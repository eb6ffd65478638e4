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
//
// The class. A walk of one metric (a heuristic's decision) does not branch on a cell's class: along a
// ray it changes between free and unknown unpredictably, and the mispredicted branches cost more than
// the work they skip. There open() sees RayCell::unknown as a value. A walk of several metrics does
// branch, once for all of them (without the branch every metric does its work on every cell, and the
// all-metrics walk ran 1.07–1.15 times slower in 2D, 1.2 in 3D), and calls open() with `unknown` a
// constant in each branch.
// So write the class-dependent work of open() without branches (masked below, an integer mask, or a
// conditional move): it then folds to the free-cell or the unknown-cell work in the walk that
// branches, and stays branch-free in the other. Where the best forms differ, EXPLORE_CLASS_IS_CONSTANT
// tells the two walks apart.
#include <cstdint>
#include <cstring>

namespace explore {

/// One cell of a ray walk as a metric sees it. `unknown` is set for open cells only.
struct RayCell {
  float p;                  ///< occupancy probability
  float entropy;            ///< binary entropy H(p), nats
  double weighted;          ///< P_v · H, with P_v = ∏ (1 − p) over the ray's cells before this one
  bool unknown;             ///< free_below ≤ p ≤ occupied_above (open cells only)
  std::uint8_t proximity;   ///< EvidenceGrid::proximity() of the cell
};

/// w where keep, else +0.0 (adding it leaves a sum of non-negative terms bit for bit unchanged).
inline double masked(double w, bool keep) {
  std::uint64_t bits;
  std::memcpy(&bits, &w, sizeof bits);
  bits &= -static_cast<std::uint64_t>(keep);
  std::memcpy(&w, &bits, sizeof w);
  return w;
}
/// Whether the walk has branched on the class, so that `unknown` is a constant here. A macro: GCC
/// decides __builtin_constant_p after inlining. A compiler that cannot, or a build without
/// optimisation, answers false and gets the branch-free form, with the same values.
#define EXPLORE_CLASS_IS_CONSTANT(unknown) __builtin_constant_p(unknown)

/// A buffer of per-cell values of one ray (a metric that must look back along its ray).
struct RayBuffer {
  double* data = nullptr;
  std::uint32_t capacity = 0;
};
/// This thread's ray buffer, grown to room for at least `cells` values with its contents kept; it stays
/// valid until the next call on this thread (walks do not nest). Out of line: a metric calls it on a
/// cold path of its walk, which then keeps the metric's state in registers.
RayBuffer thread_ray_buffer(std::uint32_t cells);

}  // namespace explore
