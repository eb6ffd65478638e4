#include "explore/learn/features.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "explore/error.h"
#include "explore/gain/info_gain.h"
#include "explore/policy/frontier.h"

namespace explore {

const char* feature_name(int i) {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (int k = 0; k < kFeatureMetricCount; ++k)
      v.push_back(std::string("ig_") + metric_name(feature_metric_index(k)));
    for (const char* n : {"distance_rel_max", "distance_rel_budget", "bearing_cos", "bearing_sin", "heading_change_cos",
                          "heading_change_sin", "travelled", "remaining_budget", "time", "unknown_visible_abs",
                          "unknown_visible_frac", "nearby_gain_share", "nearby_count_share", "gain_rate_rel",
                          "route_detour", "route_unknown_share", "frontier_distance", "frontier_faced"})
      v.push_back(n);
    return v;
  }();
  return names[static_cast<std::size_t>(i)].c_str();
}

int feature_index(const std::string& name) {
  for (int i = 0; i < kFeatureCount; ++i)
    if (name == feature_name(i)) return i;
  return -1;
}

int feature_width(const FeatureMask& mask) {
  for (int i = kFeatureCountBeforeRoutes; i < kFeatureCount; ++i)
    if (mask.on[static_cast<std::size_t>(i)]) return kFeatureCount;
  return kFeatureCountBeforeRoutes;
}

FeatureMask FeatureMask::legacy16() {
  FeatureMask m;
  for (int i = 0; i < kFeatureMetricCount + 10; ++i) m.on[static_cast<std::size_t>(i)] = true;
  return m;
}

FeatureMask FeatureMask::all() {
  FeatureMask m;
  m.on.fill(true);
  return m;
}

FeatureMask FeatureMask::from_names(const std::vector<std::string>& names, const std::string& field) {
  FeatureMask m;
  for (const auto& n : names) {
    const int i = feature_index(n);
    if (i < 0) {
      std::string known;
      for (int k = 0; k < kFeatureCount; ++k) known += (k ? ", " : "") + std::string(feature_name(k));
      throw InputError(field + ": unknown feature '" + n + "' (known: " + known + ")");
    }
    m.on[static_cast<std::size_t>(i)] = true;
  }
  return m;
}

std::vector<std::string> FeatureMask::names() const {
  std::vector<std::string> out;
  for (int i = 0; i < kFeatureCount; ++i)
    if (on[static_cast<std::size_t>(i)]) out.emplace_back(feature_name(i));
  return out;
}

namespace {

/// Features 20-23 (features.h): the way to each candidate and the frontier it faces.
void route_and_frontier_features(const Episode& ep, const std::vector<int>& feasible, const FeatureMask& needed,
                                 double scale, std::vector<FeatureVector>& out) {
  constexpr int m = kFeatureMetricCount;
  const auto& inst = ep.instance;
  const Pose& cur = inst.nodes[ep.current()];
  if (needed.on[m + 14])
    for (std::size_t i = 0; i < feasible.size(); ++i) {
      const double straight = distance(cur, inst.nodes[feasible[i]]);
      out[i][m + 14] = straight > 0 ? static_cast<float>(ep.travel_cost(feasible[i]) / straight) : 1.0f;
    }
  if (needed.on[m + 15]) {
    const std::vector<double> shares = ep.unknown_route_shares(feasible);
    for (std::size_t i = 0; i < feasible.size(); ++i)
      out[i][m + 15] = std::isfinite(shares[i]) ? static_cast<float>(shares[i]) : 1.0f;
  }
  if (!needed.on[m + 16] && !needed.on[m + 17]) return;
  const GridGeometry& g = ep.belief.geometry();
  std::vector<std::uint8_t> frontier(g.size(), 0);
  std::vector<std::array<double, 3>> frontier_at;  // cell centres
  for (const Frontier& f : find_frontiers(ep.belief, cur, 0.0))
    for (std::uint32_t c : f.free_side) {
      if (frontier[c]) continue;
      frontier[c] = 1;
      int cx, cy, cz;
      g.coords(c, cx, cy, cz);
      frontier_at.push_back({g.cell_center_x(cx), g.cell_center_y(cy), g.volumetric() ? g.cell_center_z(cz) : 0.0});
    }
  for (std::size_t i = 0; i < feasible.size(); ++i) {
    if (needed.on[m + 16]) {
      const Pose& v = inst.nodes[feasible[i]];
      double nearest = std::numeric_limits<double>::infinity();
      for (const auto& p : frontier_at) {
        const double dx = p[0] - v.x, dy = p[1] - v.y, dz = g.volumetric() ? p[2] - v.z : 0.0;
        nearest = std::min(nearest, dx * dx + dy * dy + dz * dz);
      }
      out[i][m + 16] = static_cast<float>(std::min(1.0, std::sqrt(nearest) / scale));
    }
    if (needed.on[m + 17]) {
      const RayCells& rays = inst.views[feasible[i]].cells;
      std::size_t faced = 0;
      for (std::size_t r = 0; r < rays.ray_count(); ++r) {
        bool blocked = false;
        rays.for_each_cell(r, [&](std::uint32_t c) {
          if (blocked) return;
          if (frontier_class(ep.belief, c) == FrontierCell::Occupied)
            blocked = true;
          else
            faced += frontier[c];
        });
      }
      out[i][m + 17] = rays.ray_count() > 0
                           ? static_cast<float>(static_cast<double>(faced) / static_cast<double>(rays.ray_count()))
                           : 0.0f;
    }
  }
}

}  // namespace

std::vector<FeatureVector> compute_features(const Episode& ep, const std::vector<int>& feasible,
                                            const FeatureMask& needed) {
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
    dmax = std::max(dmax, ep.travel_cost(feasible[i]));
  }
  constexpr int m = kFeatureMetricCount;  // the geometric features follow the metric ones
  std::vector<FeatureVector> out(feasible.size());
  for (std::size_t i = 0; i < feasible.size(); ++i) {
    FeatureVector& f = out[i];
    for (int k = 0; k < kFeatureMetricCount; ++k)
      f[k] = gmax[k] > 0 ? static_cast<float>(gains[i][metric[k]] / gmax[k]) : 0.0f;
    const Pose& v = inst.nodes[feasible[i]];
    const double d = ep.travel_cost(feasible[i]);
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
    const double unknown = gains[i][static_cast<int>(Metric::UnobservedVoxel)];
    f[m + 9] = static_cast<float>(unknown / (rays * std::log(2.0)));
    const double cells = static_cast<double>(inst.views[feasible[i]].cells.size());
    f[m + 10] = cells > 0 ? static_cast<float>(unknown / (cells * std::log(2.0))) : 0.0f;
  }
  route_and_frontier_features(ep, feasible, needed, scale, out);
  // Beyond the fan: the candidates whose views could share cells with this one (overlapping boxes).
  // Quadratic in the candidates, so only when the model sees one of these.
  if (!needed.on[m + 11] && !needed.on[m + 12] && !needed.on[m + 13]) return out;
  const auto unobserved = [&](std::size_t i) { return gains[i][static_cast<int>(Metric::UnobservedVoxel)]; };
  double total = 0, most = 0;
  for (std::size_t i = 0; i < feasible.size(); ++i) total += unobserved(i), most = std::max(most, unobserved(i));
  const bool boxes = inst.view_boxes.size() == inst.nodes.size();
  std::vector<double> rate(feasible.size());
  double rate_max = 0;
  for (std::size_t i = 0; i < feasible.size(); ++i) {
    double near_gain = 0;
    std::size_t near_count = 0;
    for (std::size_t j = 0; j < feasible.size(); ++j)
      if (i == j || (boxes && inst.view_boxes[feasible[i]].overlaps(inst.view_boxes[feasible[j]]))) {
        near_gain += unobserved(j);
        ++near_count;
      }
    out[i][m + 11] = total > 0 ? static_cast<float>(near_gain / total) : 0.0f;
    out[i][m + 12] = static_cast<float>(static_cast<double>(near_count) / static_cast<double>(feasible.size()));
    rate[i] = (most > 0 ? unobserved(i) / most : 0.0) / (out[i][m + 0] + 0.1);
    rate_max = std::max(rate_max, rate[i]);
  }
  for (std::size_t i = 0; i < feasible.size(); ++i)
    out[i][m + 13] = rate_max > 0 ? static_cast<float>(rate[i] / rate_max) : 0.0f;
  return out;
}

}  // namespace explore
