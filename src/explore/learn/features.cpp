#include "explore/learn/features.h"

#include <algorithm>
#include <cmath>

#include "explore/gain/info_gain.h"

namespace explore {

const char* feature_name(int i) {
  static const char* const names[kFeatureCount] = {
      "ig_average_entropy", "ig_occlusion_aware", "ig_unobserved_voxel", "ig_rear_side_voxel",
      "ig_rear_side_entropy", "ig_proximity_count", "distance_rel_max", "distance_rel_budget",
      "bearing_cos", "bearing_sin", "heading_change_cos", "heading_change_sin",
      "travelled", "remaining_budget", "time", "unknown_visible_abs"};
  return names[i];
}

std::vector<FeatureVector> compute_features(const Episode& ep, const std::vector<int>& feasible) {
  const auto& inst = ep.instance;
  const auto& g = inst.world->geometry;
  const double diag = g.diagonal();
  const double scale = std::min(ep.config.budget, ep.config.horizon * diag);
  const double remaining = std::min(ep.remaining_budget(), scale);
  const Pose& cur = inst.nodes[ep.current()];
  std::vector<GainVector> gains(feasible.size());
  GainVector gmax{};
  double dmax = 0;
  for (std::size_t i = 0; i < feasible.size(); ++i) {
    gains[i] = ep.gain(feasible[i]);
    for (int k = 0; k < kMetricCount; ++k) gmax[k] = std::max(gmax[k], gains[i][k]);
    dmax = std::max(dmax, inst.distance(ep.current(), feasible[i]));
  }
  std::vector<FeatureVector> out(feasible.size());
  for (std::size_t i = 0; i < feasible.size(); ++i) {
    FeatureVector& f = out[i];
    for (int k = 0; k < kMetricCount; ++k) f[k] = gmax[k] > 0 ? static_cast<float>(gains[i][k] / gmax[k]) : 0.0f;
    const Pose& v = inst.nodes[feasible[i]];
    const double d = inst.distance(ep.current(), feasible[i]);
    const double bearing = std::atan2(v.y - cur.y, v.x - cur.x) - cur.heading;
    const double turn = v.heading - cur.heading;
    f[6] = dmax > 0 ? static_cast<float>(d / dmax) : 0.0f;
    f[7] = remaining > 0 ? static_cast<float>(d / remaining) : 0.0f;
    f[8] = static_cast<float>(std::cos(bearing));
    f[9] = static_cast<float>(std::sin(bearing));
    f[10] = static_cast<float>(std::cos(turn));
    f[11] = static_cast<float>(std::sin(turn));
    f[12] = static_cast<float>(ep.cost / scale);
    f[13] = static_cast<float>(remaining / scale);
    f[14] = static_cast<float>(static_cast<double>(ep.step) / ep.config.horizon);
    const double rays = static_cast<double>(inst.views[feasible[i]].ray_count());
    f[15] = static_cast<float>(gains[i][static_cast<int>(Metric::UnobservedVoxel)] / (rays * std::log(2.0)));
  }
  return out;
}

}  // namespace explore
