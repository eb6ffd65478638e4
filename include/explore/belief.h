#pragma once
// The robot's belief: a log-odds occupancy (evidence) grid updated with Bayes' rule.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "explore/grid.h"

namespace explore {

struct NodeView;  // sensor/node_view.h: what integrate() reads

/// Defaults follow the reference implementation of Isler et al. (rpg_ig_active_reconstruction).
struct BeliefConfig {
  double prior = 0.5;       ///< occupancy probability of a cell never measured
  double hit = 0.7;         ///< P(occupied | ray ended here)
  double miss = 0.4;        ///< P(occupied | ray passed through)
  double clamp_min = 0.12;  ///< probabilities are clamped to [clamp_min, clamp_max]
  double clamp_max = 0.97;
  double free_below = 0.2;      ///< class "free" if p < free_below
  double occupied_above = 0.8;  ///< class "occupied" if p > occupied_above; in between: "unknown"
  int proximity_depth = 6;      ///< cells behind an observed surface that Proximity Count weighs
  /// true: every ray is one measurement (a cell crossed by k rays of a scan gets k updates, as in
  /// beam-based 2D occupancy mapping: near cells become certain faster than far ones). false: OctoMap's
  /// insertPointCloud behaviour, each cell updated at most once per scan (occupied wins).
  bool per_ray_updates = true;
};

void validate(const BeliefConfig& config, const std::string& prefix);

inline double logit(double p) { return std::log(p / (1.0 - p)); }
/// Binary entropy in nats; 0 at p = 0 or 1.
inline double binary_entropy(double p) {
  if (p <= 0.0 || p >= 1.0) return 0.0;
  return -p * std::log(p) - (1.0 - p) * std::log(1.0 - p);
}

enum class BeliefClass : std::uint8_t { Free, Unknown, Occupied };

/// Per-cell values the information-gain metrics read, cached so evaluating a candidate never calls exp
/// or log: they change only for the cells a measurement touches.
struct CellBelief {
  float p;        ///< occupancy probability
  float entropy;  ///< binary entropy of p (nats)
};

class EvidenceGrid {
 public:
  EvidenceGrid(const GridGeometry& geometry, const BeliefConfig& config);

  /// Integrates one scan (per ray, or per unique cell: see BeliefConfig::per_ray_updates), then records, for Proximity
  /// Count, how far behind each observed surface the cells along the ray lie. Cost: O(cells in the view).
  void integrate(const NodeView& view);

  double probability(std::uint32_t cell) const { return cache_[cell].p; }
  BeliefClass classify(std::uint32_t cell) const { return classify_p(cache_[cell].p); }
  BeliefClass classify_p(float p) const {
    return p < free_below_ ? BeliefClass::Free : p > occupied_above_ ? BeliefClass::Occupied : BeliefClass::Unknown;
  }
  const std::vector<CellBelief>& cells() const { return cache_; }
  /// Whether any measurement has touched the cell (its probability has left the prior), as a SLAM map
  /// tells a cell it has seen from one it has not (the frontier policies read the belief so).
  bool measured(std::uint32_t cell) const { return cache_[cell].p != static_cast<float>(config_.prior); }
  /// Proximity weight of a cell: proximity_depth + 1 − k for a cell k ∈ [1, depth] cells behind an
  /// observed surface point (along the ray that observed it, minimum k over all rays), else 0.
  const std::vector<std::uint8_t>& proximity() const { return proximity_; }
  const GridGeometry& geometry() const { return geometry_; }
  const BeliefConfig& config() const { return config_; }
  float free_below() const { return free_below_; }
  float occupied_above() const { return occupied_above_; }

  /// Sets one cell's log-odds directly (for tests and hand-built beliefs).
  void set_probability(std::uint32_t cell, double p);

  /// Sets every cell at once from occupancy levels as a ROS OccupancyGrid carries them: level v in 0..100
  /// to probability v / 100 clamped to [clamp_min, clamp_max], −1 (unknown) to the prior; what integrate
  /// recorded behind surfaces is cleared. The same contents as set_probability cell by cell on a fresh
  /// grid, in one pass (a 1000 × 1000 map costs 101 logarithms, not a million). Throws InputError naming
  /// `what` and the first cell outside −1..100 (or a size that is not the grid's), leaving the grid as it was.
  void assign_levels(const std::vector<std::int8_t>& levels, const std::string& what);

  /// Takes `other`'s contents (same grid and model) into this grid's own memory, without reallocating:
  /// read-only views of cells() handed out earlier stay valid and see the new values.
  void assign_contents(const EvidenceGrid& other);

  /// Counts changes (integrate, set_probability, assign_contents), so a cache of values read from the belief can tell
  /// whether it is still current.
  std::uint64_t revision() const { return revision_; }

 private:
  void update(std::uint32_t cell, float delta);

  GridGeometry geometry_;
  BeliefConfig config_;
  float l_hit_, l_miss_, l_min_, l_max_, free_below_, occupied_above_;
  std::vector<float> log_odds_;
  std::vector<CellBelief> cache_;
  std::vector<std::uint8_t> proximity_;
  std::uint64_t revision_ = 0;
};

}  // namespace explore
