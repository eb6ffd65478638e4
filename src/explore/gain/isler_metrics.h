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
  void open(const RayCell& c) {
    if (EXPLORE_CLASS_IS_CONSTANT(c.unknown)) {
      if (c.unknown) sum += c.weighted;  // the branch is the walk's: no +0.0 on the free cells' chain
    } else {
      sum += masked(c.weighted, c.unknown);
    }
  }
  void occupied(const RayCell&) {}
  double value(long) const { return sum; }
};

/// Rays that end in an occupied cell entered from an unknown cell.
struct RearSideVoxel {
  static constexpr const char* kName = "rear_side_voxel";
  static constexpr bool kFeature = true, kDefaultPolicy = true;
  long rays = 0;
  bool previous_unknown = false;
  void begin_ray() { previous_unknown = false; }
  void any(const RayCell&) {}
  void open(const RayCell& c) { previous_unknown = c.unknown; }
  void occupied(const RayCell&) {
    if (previous_unknown) ++rays;
  }
  double value(long) const { return static_cast<double>(rays); }
};

/// For those rays, Σ P_v · H over the unknown run just before the occupied cell plus the occupied
/// cell's own P_v · H. Where the walk branches on the class, the run is a running sum reset on every free
/// cell. Where it does not, that sum would need a mask on its chain of dependent additions (about 1.5
/// times slower than the branch), so the run is summed when the ray ends instead, from the P_v · H of the
/// ray's open cells kept in a buffer, in the order the running sum adds them: the same value bit for bit.
struct RearSideEntropy {
  static constexpr const char* kName = "rear_side_entropy";
  static constexpr bool kFeature = true, kDefaultPolicy = true;
  double sum = 0;
  double unknown_run = 0;  // the running sum (a walk that branches on the class)
  std::uint32_t open_cells = 0, run_begin = 0;  // the buffer's form: open cells so far, where the run began
  RayBuffer weighted;
  bool previous_unknown = false;

  void begin_ray() {
    unknown_run = 0, open_cells = 0, run_begin = 0, previous_unknown = false;
  }
  void any(const RayCell&) {}
  void open(const RayCell& c) {
    if (EXPLORE_CLASS_IS_CONSTANT(c.unknown)) {
      unknown_run = c.unknown ? unknown_run + c.weighted : 0.0;
    } else {
      if (open_cells == weighted.capacity) weighted = thread_ray_buffer(2 * open_cells + 256);
      weighted.data[open_cells++] = c.weighted;
      run_begin = c.unknown ? run_begin : open_cells;  // a conditional move
    }
    previous_unknown = c.unknown;
  }
  void occupied(const RayCell& c) {
    if (!previous_unknown) return;
    if (open_cells > 0) {  // the buffer's form (the running sum's leaves open_cells at 0)
      unknown_run = 0;
      for (std::uint32_t k = run_begin; k < open_cells; ++k) unknown_run += weighted.data[k];
    }
    sum += unknown_run + c.weighted;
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
  void open(const RayCell& c) { sum += c.proximity & -static_cast<long>(c.unknown); }
  void occupied(const RayCell&) {}
  double value(long) const { return sum; }
};

}  // namespace explore::metrics
