#include "explore/eval/episode_trace.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numeric>
#include <optional>

#include "explore/episode/policy.h"
#include "explore/learn/features.h"
#include "explore/sensor/camera.h"
#include "explore/world/geodesic.h"

namespace explore {

namespace {

constexpr std::uint8_t kUnmeasured = 255;

/// x with `digits` significant digits, so that the JSON text carries no more than the report draws.
double round_sig(double x, int digits) {
  if (!std::isfinite(x) || x == 0.0) return x;
  char text[32];
  std::snprintf(text, sizeof text, "%.*g", digits, x);
  return std::strtod(text, nullptr);
}

/// Ascending indices as the first index and the differences to the previous one.
template <class Index>
nlohmann::json delta_coded(const std::vector<Index>& ascending) {
  nlohmann::json out = nlohmann::json::array();
  long long previous = 0;
  for (std::size_t i = 0; i < ascending.size(); ++i) {
    const auto v = static_cast<long long>(ascending[i]);
    out.push_back(i == 0 ? v : v - previous);
    previous = v;
  }
  return out;
}

nlohmann::json point_json(const Pose& p, bool volumetric) {
  if (volumetric) return {round_sig(p.x, 6), round_sig(p.y, 6), round_sig(p.z, 6)};
  return {round_sig(p.x, 6), round_sig(p.y, 6)};
}

nlohmann::json sensor_json(const SensorConfig& s) {
  if (s.kind == SensorKind::Laser)
    return {{"kind", "laser"}, {"fov_deg", s.laser.fov_deg}, {"range", s.laser.range}, {"rays", s.laser.rays}};
  const CameraConfig& c = s.camera;
  const double deg = 180.0 / kPi;
  return {{"kind", "camera"},
          {"hfov_deg", round_sig(2.0 * std::atan(0.5 * c.width / c.fx) * deg, 4)},
          {"vfov_deg", round_sig(2.0 * std::atan(0.5 * c.height / c.fy) * deg, 4)},
          {"min_range", c.min_range},
          {"max_range", c.max_range}};
}

/// The camera's apex and the four corners of its far cap, top-left first, clockwise.
nlohmann::json frustum_json(const CameraConfig& c, const Pose& pose) {
  nlohmann::json f = nlohmann::json::array({point_json(pose, true)});
  const double u[4] = {0.0, c.width - 1.0, c.width - 1.0, 0.0};
  const double v[4] = {0.0, 0.0, c.height - 1.0, c.height - 1.0};
  for (int k = 0; k < 4; ++k) {
    const Vec3 d = pixel_direction(c, pose, u[k], v[k]);
    Pose corner = pose;
    corner.x += d[0] * c.max_range, corner.y += d[1] * c.max_range, corner.z += d[2] * c.max_range;
    f.push_back(point_json(corner, true));
  }
  return f;
}

std::string score_name_of(const std::string& policy) {
  if (policy.rfind("explore:", 0) == 0) return "predicted advantage (the learner's Q minus its state mean)";
  for (int m = 0; m < kMetricCount; ++m)
    if (policy == metric_name(m)) return "IG/sum IG - lambda * d/sum d";
  return "score";
}

}  // namespace

EpisodeTrace::EpisodeTrace(const ProblemInstance& instance, const ExperimentConfig& config)
    : instance_(instance),
      config_(config),
      level_(instance.world->geometry.size(), kUnmeasured),
      covered_(instance.object_count(), 0),
      metrics_(instance.nodes.size()),
      has_metrics_(instance.nodes.size(), 0) {}

void EpisodeTrace::on_state(const Episode& episode) {
  // The whole grid is compared, not only the view's cells: whatever changed the belief is recorded.
  const float prior = static_cast<float>(config_.episode.belief.prior);
  std::vector<std::uint32_t> cells;
  nlohmann::json levels = nlohmann::json::array();
  const auto& belief = episode.belief.cells();
  for (std::uint32_t i = 0; i < belief.size(); ++i) {
    if (level_[i] == kUnmeasured && belief[i].p == prior) continue;
    const std::uint8_t level = belief_level(belief[i].p);
    if (level == level_[i]) continue;
    level_[i] = level;
    cells.push_back(i);
    levels.push_back(level);
  }
  std::vector<std::uint32_t> covered;
  const auto& now = episode.coverage.covered();
  for (std::size_t id = 0; id < now.size(); ++id)
    if (now[id] && !covered_[id]) covered_[id] = 1, covered.push_back(instance_.object_cells[id]);
  std::sort(covered.begin(), covered.end());
  states_.push_back({{"belief", {delta_coded(cells), std::move(levels)}}, {"covered", delta_coded(covered)}});
}

void EpisodeTrace::on_decision(const Episode& episode, const std::vector<int>& feasible, const Policy& policy,
                               int chosen) {
  const std::vector<double>& scores = policy.last_scores();
  const bool scored = scores.size() == feasible.size();
  if (scored && score_name_.empty()) score_name_ = score_name_of(policy.name());
  nlohmann::json d = {{"feasible", delta_coded(feasible)}, {"chosen", chosen}};
  d["scores"] = nullptr;
  if (scored) {
    nlohmann::json s = nlohmann::json::array();
    for (double v : scores) s.push_back(round_sig(v, 4));
    d["scores"] = std::move(s);
  }

  std::vector<int> changed;
  nlohmann::json metric_values = nlohmann::json::array();
  for (int n : feasible) {
    const GainVector& g = episode.gain(n);
    if (has_metrics_[n] && g == metrics_[n]) continue;
    metrics_[n] = g, has_metrics_[n] = 1;
    changed.push_back(n);
    for (double v : g) metric_values.push_back(round_sig(v, 4));
  }
  d["metrics"] = {{"nodes", delta_coded(changed)}, {"values", std::move(metric_values)}};

  // Features of the best-scored candidates (the nearest when the policy does not score) and the chosen one.
  std::vector<std::size_t> order(feasible.size());
  std::iota(order.begin(), order.end(), 0);
  const int here = episode.current();
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (scored) return scores[a] > scores[b];
    return instance_.distance(here, feasible[a]) < instance_.distance(here, feasible[b]);
  });
  order.resize(std::min(order.size(), kTracedFeatureCandidates));
  const auto at = std::lower_bound(feasible.begin(), feasible.end(), chosen);
  order.push_back(static_cast<std::size_t>(at - feasible.begin()));
  std::sort(order.begin(), order.end());
  order.erase(std::unique(order.begin(), order.end()), order.end());
  const std::vector<FeatureVector> features = compute_features(episode, feasible);
  std::vector<int> featured;
  nlohmann::json feature_values = nlohmann::json::array();
  for (std::size_t k : order) {
    featured.push_back(feasible[k]);
    for (float v : features[k]) feature_values.push_back(round_sig(v, 4));
  }
  d["features"] = {{"nodes", delta_coded(featured)}, {"values", std::move(feature_values)}};
  decisions_.push_back(std::move(d));
}

nlohmann::json EpisodeTrace::to_json(const EpisodeRecord& record, const EpisodeResult& result, std::size_t id,
                                     std::size_t world_id) const {
  const World& world = *instance_.world;
  const bool volumetric = world.geometry.volumetric();
  nlohmann::json j = {{"format", 1},
                      {"id", id},
                      {"instance", record.instance},
                      {"world", world_id},
                      {"node_set", record.node_set},
                      {"policy", record.policy},
                      {"seed", std::to_string(record.seed)},
                      {"dims", volumetric ? 3 : 2},
                      {"horizon", config_.episode.horizon},
                      {"sensor", sensor_json(config_.sensor)}};
  j["budget"] =
      std::isfinite(config_.episode.budget) ? nlohmann::json(config_.episode.budget) : nlohmann::json(nullptr);
  nlohmann::json nodes = nlohmann::json::array();
  for (const Pose& p : instance_.nodes) {
    if (volumetric)
      nodes.push_back({round_sig(p.x, 6), round_sig(p.y, 6), round_sig(p.z, 6), round_sig(p.heading, 6),
                       round_sig(p.pitch, 6), round_sig(p.roll, 6)});
    else
      nodes.push_back({round_sig(p.x, 6), round_sig(p.y, 6), round_sig(p.heading, 6)});
  }
  j["nodes"] = std::move(nodes);
  j["path"] = result.path;
  nlohmann::json routes = nlohmann::json::array(), frusta = nlohmann::json::array();
  auto add_route = [&](const std::vector<Pose>& route) {
    nlohmann::json line = nlohmann::json::array();
    for (const Pose& p : route) line.push_back(point_json(p, volumetric));
    routes.push_back(std::move(line));
  };
  if (!result.routes.empty()) {  // travel.known: belief: as driven, replanning included
    // A robot stranded on its way (Episode::stranded) made a last decision without a scan: the trace
    // shows the episode up to its last scan, one route per step of the path.
    for (std::size_t k = 0; k + 1 < result.path.size(); ++k) add_route(result.routes[k]);
  } else {
    std::optional<GeodesicRouter> router;  // the world's cells padded once for all the episode's routes
    if (config_.travel == TravelCost::Geodesic) router.emplace(world);
    for (std::size_t k = 0; k + 1 < result.path.size(); ++k) {
      const Pose& a = instance_.nodes[static_cast<std::size_t>(result.path[k])];
      const Pose& b = instance_.nodes[static_cast<std::size_t>(result.path[k + 1])];
      add_route(router ? router->path(a, b) : std::vector<Pose>{a, b});
    }
  }
  j["routes"] = std::move(routes);
  if (volumetric && config_.sensor.kind == SensorKind::DepthCamera) {
    for (int n : result.path)
      frusta.push_back(frustum_json(config_.sensor.camera, instance_.nodes[static_cast<std::size_t>(n)]));
    j["frusta"] = std::move(frusta);
  }
  nlohmann::json metric_names = nlohmann::json::array(), feature_names = nlohmann::json::array();
  for (int m = 0; m < kMetricCount; ++m) metric_names.push_back(metric_name(m));
  for (int f = 0; f < kFeatureCount; ++f) feature_names.push_back(feature_name(f));
  j["metric_names"] = std::move(metric_names);
  j["feature_names"] = std::move(feature_names);
  j["score_name"] = score_name_.empty() ? nlohmann::json(nullptr) : nlohmann::json(score_name_);

  // States: one per scan; the rewards and costs are the replay's, step k of the result being action k.
  nlohmann::json states = nlohmann::json::array();
  for (std::size_t k = 0; k < std::min(states_.size(), result.path.size()); ++k) {
    nlohmann::json s = states_[k];
    s["reward"] = k == 0 ? 0.0 : round_sig(result.step_reward[k - 1], 6);
    s["cumulative"] = k == 0 ? 0.0 : round_sig(result.cumulative_reward[k - 1], 6);
    s["cost"] = k == 0 ? 0.0 : round_sig(result.cumulative_cost[k - 1], 6);
    states.push_back(std::move(s));
  }
  j["states"] = std::move(states);
  nlohmann::json decisions = nlohmann::json::array();  // one per action of the path (see routes above)
  for (std::size_t k = 0; k < decisions_.size() && k + 1 < result.path.size(); ++k) decisions.push_back(decisions_[k]);
  j["decisions"] = std::move(decisions);
  return j;
}

nlohmann::json world_trace_json(const World& world, std::size_t world_id) {
  const GridGeometry& g = world.geometry;
  nlohmann::json runs = nlohmann::json::array();
  for (std::size_t i = 0; i < world.cells.size();) {
    std::size_t end = i;
    while (end < world.cells.size() && world.cells[end] == world.cells[i]) ++end;
    runs.push_back(static_cast<int>(world.cells[i]));
    runs.push_back(end - i);
    i = end;
  }
  return {{"format", 1},
          {"id", world_id},
          {"dims", g.volumetric() ? 3 : 2},
          {"width", g.width},
          {"height", g.height},
          {"depth", g.depth},
          {"resolution", g.resolution},
          {"origin", {g.origin_x, g.origin_y, g.origin_z}},
          {"source", world.source},
          {"cells", std::move(runs)}};
}

}  // namespace explore
