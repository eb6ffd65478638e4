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
// The class. The walk does not branch on whether an open cell is free or unknown: along a ray the
// class changes unpredictably (a cell measured once or twice is still unknown, its neighbour measured
// four times is free), and the mispredicted branches cost more than the work they skip (a walk whose
// branches the predictor has just seen ran 1.3 times faster). open() gets the class as a mask,
// RayCell::free, and does its class-dependent work without branches: unknown_only() on a double (a
// bitwise and-not in the floating-point registers, so a running sum's chain gains one cheap
// operation and no trip through an integer register) and `& ~c.free` on an integer. Adding the +0.0
// of a free cell leaves a sum of non-negative terms bit for bit unchanged, so the values are those of
// a walk that branches.
#include <cstdint>
#include <cstring>
#if defined(__SSE2__) && defined(__x86_64__)
#include <emmintrin.h>
#define EXPLORE_MASK_IN_SSE2 1  // masks in SSE2 registers (x86-64; elsewhere, bitwise on integers)
#endif

namespace explore {

/// A cell's class as a mask in a floating-point register (all bits set for a free cell): masking a double
/// with it takes one instruction, where an integer mask would move the double to an integer register
/// and back.
#ifdef EXPLORE_MASK_IN_SSE2
using DoubleMask = __m128d;
#else
using DoubleMask = double;
#endif

/// One cell of a ray walk as a metric sees it. The class fields are set for open cells only.
struct RayCell {
  float p;                 ///< occupancy probability
  float entropy;           ///< binary entropy H(p), nats
  double weighted;         ///< P_v · H, with P_v = ∏ (1 − p) over the ray's cells before this one
  std::int64_t free;       ///< −1 (all bits set) for a free cell (p < free_below), 0 for an unknown one
  DoubleMask free_double;  ///< the same mask, for unknown_only()
  std::uint8_t proximity;  ///< EvidenceGrid::proximity() of the cell
  bool unknown() const { return free == 0; }
};

/// w for an unknown cell, +0.0 for a free one, without a branch.
inline double unknown_only(double w, const RayCell& c) {
#ifdef EXPLORE_MASK_IN_SSE2
#if defined(__GNUC__) && !defined(__clang__)
  __m128d v;
  asm("" : "=x"(v) : "0"(w));  // w as the low lane, the upper one as it is: GCC zeroes it for _mm_set_sd
#else
  const __m128d v = _mm_set_sd(w);  // Clang drops the zeroing where the upper lane is unused
#endif
  return _mm_cvtsd_f64(_mm_andnot_pd(c.free_double, v));
#else
  std::uint64_t bits;
  std::memcpy(&bits, &w, sizeof bits);
  bits &= ~static_cast<std::uint64_t>(c.free);
  std::memcpy(&w, &bits, sizeof w);
  return w;
#endif
}

/// The class mask of an open cell (−1 when p < free_below), from the bits of p and of the threshold:
/// for non-negative floats the order of their bit patterns is the order of their values, so the sign of
/// the integer difference is the comparison (a subtraction and a shift, no compare-and-set). A belief's
/// probabilities lie in [0, 1] and its thresholds in (0, 1) (EvidenceGrid checks them).
inline std::int64_t free_mask(std::uint32_t p_bits, std::uint32_t free_below_bits) {
  return (static_cast<std::int64_t>(p_bits) - static_cast<std::int64_t>(free_below_bits)) >> 63;
}
/// The mask in a floating-point register, for unknown_only().
inline DoubleMask double_mask(std::int64_t mask) {
#ifdef EXPLORE_MASK_IN_SSE2
  return _mm_castsi128_pd(_mm_cvtsi64_si128(mask));
#else
  double d;
  std::memcpy(&d, &mask, sizeof d);
  return d;
#endif
}

}  // namespace explore
