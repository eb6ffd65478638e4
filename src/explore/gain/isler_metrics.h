#pragma once
// The six volumetric information-gain metrics of Isler, Sabzevari, Delmerico & Scaramuzza (ICRA 2016),
// as plug-ins of the fused walk (gain/metric.h). Their definitions are in gain/info_gain.h.
#include <cstdint>

#include "explore/gain/metric.h"

namespace explore::metrics {

/// Σ H / number of cells, over every cell of every ray.
struct AverageEntropy {
  static constexpr const char* kName = "average_entropy";
  static constexpr bool kFeature = true, kDefaultPolicy = true;
  double sum = 0;
  void begin_ray() {}
  void any(const RayCell& c) { sum += c.entropy; }
  void open(const RayCell&) {}
  void occupied(const RayCell&) {}
  double value(long walked) const { return walked > 0 ? sum / walked : 0.0; }
};

/// Σ P_v · H over every cell.
struct OcclusionAware {
  static constexpr const char* kName = "occlusion_aware";
  static constexpr bool kFeature = true, kDefaultPolicy = true;
  double sum = 0;
  void begin_ray() {}
  void any(const RayCell& c) { sum += c.weighted; }
  void open(const RayCell&) {}
  void occupied(const RayCell&) {}
  double value(long) const { return sum; }
};

/// Σ P_v · H over unknown cells (a free cell adds +0.0, which leaves the sum bit for bit the same).
struct UnobservedVoxel {
  static constexpr const char* kName = "unobserved_voxel";
  static constexpr bool kFeature = true, kDefaultPolicy = true;
  double sum = 0;
  void begin_ray() {}
  void any(const RayCell&) {}
  void open(const RayCell& c) { sum += unknown_only(c.weighted, c); }
  void occupied(const RayCell&) {}
  double value(long) const { return sum; }
};

/// Rays that end in an occupied cell entered from an unknown cell.
struct RearSideVoxel {
  static constexpr const char* kName = "rear_side_voxel";
  static constexpr bool kFeature = true, kDefaultPolicy = true;
  long rays = 0;
  std::int64_t previous_free = -1;  // the ray's first cell has no unknown cell before it
  void begin_ray() { previous_free = -1; }
  void any(const RayCell&) {}
  void open(const RayCell& c) { previous_free = c.free; }
  void occupied(const RayCell&) {
    if (!previous_free) ++rays;
  }
  double value(long) const { return static_cast<double>(rays); }
};

/// For those rays, Σ P_v · H over the unknown run just before the occupied cell plus the occupied
/// cell's own P_v · H: a running sum of the run, which a free cell resets to +0.0 (a mask, not a branch).
struct RearSideEntropy {
  static constexpr const char* kName = "rear_side_entropy";
  static constexpr bool kFeature = true, kDefaultPolicy = true;
  double sum = 0;
  double unknown_run = 0;
  std::int64_t previous_free = -1;

  void begin_ray() { unknown_run = 0, previous_free = -1; }
  void any(const RayCell&) {}
  void open(const RayCell& c) {
    unknown_run = unknown_only(unknown_run + c.weighted, c);
    previous_free = c.free;
  }
  void occupied(const RayCell& c) {
    if (!previous_free) sum += unknown_run + c.weighted;
  }
  double value(long) const { return sum; }
};

/// Σ over unknown cells of their proximity weight (EvidenceGrid::proximity).
struct ProximityCount {
  static constexpr const char* kName = "proximity_count";
  static constexpr bool kFeature = true, kDefaultPolicy = true;
  long sum = 0;  // integers: exactly the double sum of the weights, with no conversion per cell
  void begin_ray() {}
  void any(const RayCell&) {}
  void open(const RayCell& c) { sum += c.proximity & ~c.free; }
  void occupied(const RayCell&) {}
  double value(long) const { return sum; }
};

}  // namespace explore::metrics
