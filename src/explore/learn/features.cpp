#include "explore/learn/features.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "explore/gain/info_gain.h"

namespace explore {

const char* feature_name(int i) {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (int k = 0; k < kFeatureMetricCount; ++k) v.push_back(std::string("ig_") + metric_name(feature_metric_index(k)));
    for (const char* n : {"distance_rel_max", "distance_rel_budget", "bearing_cos", "bearing_sin", "heading_change_cos",
                          "heading_change_sin", "travelled", "remaining_budget", "time", "unknown_visible_abs"})
      v.push_back(n);
    return v;
  }();
  return names[static_cast<std::size_t>(i)].c_str();
}

std::vector<FeatureVector> compute_features(const Episode& ep, const std::vector<int>& feasible) {
  const auto& inst = ep.instance;
  const auto& g = inst.world->geometry;
  const double diag = g.diagonal();
  const double scale = std::min(ep.config.budget, ep.config.horizon * diag);
  const double remaining = std::min(ep.remaining_budget(), scale);
  const Pose& cur = inst.nodes[ep.current()];
  std::vector<GainVector> gains(feasible.size());
  std::array<int, kFeatureMetricCount> metric{};  // GainVector index of each feature metric
  for (int k = 0; k < kFeatureMetricCount; ++k) metric[k] = feature_metric_index(k);
  std::array<double, kFeatureMetricCount> gmax{};
  double dmax = 0;
  for (std::size_t i = 0; i < feasible.size(); ++i) {
    gains[i] = ep.gain(feasible[i]);
    for (int k = 0; k < kFeatureMetricCount; ++k) gmax[k] = std::max(gmax[k], gains[i][metric[k]]);
    dmax = std::max(dmax, inst.distance(ep.current(), feasible[i]));
  }
  constexpr int m = kFeatureMetricCount;  // the geometric features follow the metric ones
  std::vector<FeatureVector> out(feasible.size());
  for (std::size_t i = 0; i < feasible.size(); ++i) {
    FeatureVector& f = out[i];
    for (int k = 0; k < kFeatureMetricCount; ++k)
      f[k] = gmax[k] > 0 ? static_cast<float>(gains[i][metric[k]] / gmax[k]) : 0.0f;
    const Pose& v = inst.nodes[feasible[i]];
    const double d = inst.distance(ep.current(), feasible[i]);
    const double bearing = std::atan2(v.y - cur.y, v.x - cur.x) - cur.heading;
    const double turn = v.heading - cur.heading;
    f[m + 0] = dmax > 0 ? static_cast<float>(d / dmax) : 0.0f;
    f[m + 1] = remaining > 0 ? static_cast<float>(d / remaining) : 0.0f;
    f[m + 2] = static_cast<float>(std::cos(bearing));
    f[m + 3] = static_cast<float>(std::sin(bearing));
    f[m + 4] = static_cast<float>(std::cos(turn));
    f[m + 5] = static_cast<float>(std::sin(turn));
    f[m + 6] = static_cast<float>(ep.cost / scale);
    f[m + 7] = static_cast<float>(remaining / scale);
    f[m + 8] = static_cast<float>(static_cast<double>(ep.step) / ep.config.horizon);
    const double rays = static_cast<double>(inst.views[feasible[i]].ray_count());
    f[m + 9] = static_cast<float>(gains[i][static_cast<int>(Metric::UnobservedVoxel)] / (rays * std::log(2.0)));
  }
  return out;
}

}  // namespace explore
