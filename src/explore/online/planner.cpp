// The online planner (include/explore/planner.h): the policies of the registry, run on an Episode that
// is picked up from the robot's state at each call instead of being simulated from a ground truth.
// Part of explore::core; Planner::from_config_file, which reads the CLI's configuration, is in the full
// library (api/planner_config.cpp).
#include "explore/planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "explore/error.h"
#include "explore/core/parallel.h"
#include "explore/core/rng.h"
#include "explore/episode/instance.h"
#include "explore/episode/policy.h"
#include "explore/gain/info_gain.h"
#include "explore/policy/policy.h"
#include "explore/views.h"

namespace explore {

std::vector<std::string> metric_names() {
  std::vector<std::string> names;
  for (int k = 0; k < kMetricCount; ++k) names.emplace_back(metric_name(k));
  return names;
}
namespace {

/// Policies that read the ground truth (Episode::coverage or the world's objects).
bool clairvoyant(const std::string& name) {
  return name == "greedy" || name == "oracle" || name == "oracle_open_loop" || name == "oracle_argmax_q" ||
         name == "hallucinating_oracle";
}

/// Whether `p` lies in a cell of `g` (belief travel routes from cell to cell).
bool inside(const GridGeometry& g, const Pose& p) {
  int cx, cy, cz = 0;
  return g.volumetric() ? g.cell_of(p.x, p.y, p.z, cx, cy, cz) : g.cell_of(p.x, p.y, cx, cy);
}

/// The world the candidates' rays are cast in: the grid, Free everywhere but the outside cells.
std::shared_ptr<World> make_region(const GridGeometry& grid, const std::vector<std::uint8_t>& outside) {
  auto region = std::make_shared<World>();
  region->geometry = grid;
  region->cells.assign(grid.size(), CellState::Free);
  for (std::size_t i = 0; i < outside.size(); ++i)
    if (outside[i]) region->cells[i] = CellState::Outside;
  region->source = "planner grid";
  return region;
}

/// The policies `c.policy` may name: the built-in ones and the families of c.policy_plugins.
std::shared_ptr<const PolicyRegistry> planner_registry(const PlannerConfig& c) {
  auto registry = std::make_shared<PolicyRegistry>();
  for (std::size_t k = 0; k < c.policy_plugins.size(); ++k) {
    if (!c.policy_plugins[k]) throw InputError("policy_plugins: entry " + std::to_string(k) + " is null");
    try {
      registry->add_family(c.policy_plugins[k]->family);
    } catch (const std::logic_error&) {
      throw InputError("policy_plugins: " + c.policy_plugins[k]->family.prefix + " is given twice");
    }
  }
  return registry;
}

void validate(const PlannerConfig& c, const PolicyRegistry& registry) {
  const GridGeometry& g = c.grid;
  if (g.width < 1 || g.height < 1 || g.depth < 1) throw InputError("grid: width, height and depth must be at least 1");
  if (!(g.resolution > 0) || !std::isfinite(g.resolution)) throw InputError("grid.resolution: must be positive");
  if (g.dims != 2 && g.dims != 3) throw InputError("grid.dims: must be 2 or 3");
  if (g.dims == 2 && g.depth != 1) throw InputError("grid.depth: must be 1 for a 2D grid");
  if (!c.outside.empty() && c.outside.size() != g.size())
    throw InputError("outside: " + std::to_string(c.outside.size()) + " entries for a grid of " +
                     std::to_string(g.size()) + " cells");
  const bool laser = c.sensor.kind == SensorKind::Laser;
  if (laser == g.volumetric())
    throw InputError(std::string("sensor.type: ") + sensor_kind_name(c.sensor.kind) + " does not fit a " +
                     (g.volumetric() ? "3D" : "2D") + " grid");
  if (laser)
    validate(c.sensor.laser, "sensor.");
  else
    validate(c.sensor.camera, "sensor.camera.");
  validate(c.episode);
  if (c.episode.travel_inflation > 0 && c.episode.travel_known != TravelKnown::Belief)
    throw InputError(
        "travel.inflation: the online planner measures straight lines unless it plans on its belief; "
        "a footprint needs travel.known: belief");
  if (c.episode.travel_inflation > 0 && g.volumetric())
    throw InputError("travel.inflation: a footprint is supported on 2D maps only");
  if (!(c.lambda >= 0) || !std::isfinite(c.lambda)) throw InputError("lambda: must be finite and >= 0");
  if (c.threads < 0) throw InputError("threads: must be >= 0 (0 = every core)");
  if (clairvoyant(c.policy))
    throw InputError("policy: '" + c.policy +
                     "' reads the ground truth, which an online planner does not have; evaluate it offline "
                     "(explore eval, explore::run_evaluation)");
  // A learned policy without the component that runs it: say where it comes from, not just "unknown".
  const std::string learned = "explore:";
  bool has_learned = false;
  for (const PolicyInfo& p : registry.policies()) has_learned |= p.name.rfind(learned, 0) == 0;
  if (c.policy.rfind(learned, 0) == 0 && !has_learned)
    throw InputError("policy: '" + c.policy +
                     "' is a learned policy, which needs explore::learned_policies() (explore/model.h, the learn "
                     "component) in PlannerConfig::policy_plugins; Planner::from_config_file adds it");
  registry.check(c.policy);
}

}  // namespace

struct Planner::State {
  PlannerConfig config;
  std::shared_ptr<const World> region;
  /// Shared, so that a read-only view handed out (belief_handle) keeps a grid that a re-basing
  /// set_belief replaced alive; its memory never moves otherwise.
  std::shared_ptr<EvidenceGrid> belief;
  std::vector<Pose> candidates;
  std::vector<std::uint8_t> visited;
  /// Candidates plus one last node for the robot's current pose: the policies' episode state.
  ProblemInstance instance;
  std::shared_ptr<const PolicyRegistry> registry;  ///< what `policy` is made from (planner_registry)
  std::unique_ptr<Policy> policy;
  Rng rng;
  /// Belief travel: the grid routes are planned on, kept between decisions and updated cell by cell
  /// (Episode::swap_travel_grid), and the belief revision it reflects; reset when the grid changes.
  std::optional<TravelGrid> travel_grid;
  std::uint64_t travel_grid_revision = 0;

  State(PlannerConfig c, std::shared_ptr<const PolicyRegistry> policies)
      : config(std::move(c)),
        region(make_region(config.grid, config.outside)),
        belief(std::make_shared<EvidenceGrid>(config.grid, config.episode.belief)),
        registry(std::move(policies)),
        rng(config.seed) {
    new_policy();
  }

  /// A fresh policy object: one serves one candidate set (policies may keep state between steps).
  void new_policy() {
    PolicySettings settings;
    settings.lambda = config.lambda;
    policy = registry->make(config.policy, settings);
  }

  /// Rebuilds the candidates' views on the current grid (their rays ignore obstacles, so they depend
  /// on the grid and its outside cells only).
  void build_instance() {
    instance = ProblemInstance();
    instance.world = region;
    instance.nodes = candidates;
    instance.nodes.push_back(Pose{});  // the current pose, set by next_view
    instance.label = "planner candidates";
    instance.views.resize(candidates.size() + 1);  // the last, the current pose's, sees nothing
    instance.view_boxes.resize(candidates.size() + 1);
    parallel_for(candidates.size(), resolve_threads(config.threads), [&](std::size_t i) {
      instance.views[i] = compute_node_view(*region, candidates[i], config.sensor);
      instance.view_boxes[i] = view_box(region->geometry, instance.views[i]);
    });
    instance.view_boxes.back() = view_box(region->geometry, instance.views.back());
    instance.object_hits.assign(instance.nodes.size(), {});
    instance.distances = distance_table(instance.nodes);
  }

  /// Moves the current-pose node to `pose` and refreshes its row and column of the distance table.
  void place_current(const Pose& pose) {
    const std::size_t n = instance.nodes.size(), cur = n - 1;
    instance.nodes[cur] = pose;
    if (instance.distances.empty()) return;
    for (std::size_t a = 0; a < n; ++a) {
      instance.distances[cur * n + a] = explore::distance(instance.nodes[cur], instance.nodes[a]);
      instance.distances[a * n + cur] = explore::distance(instance.nodes[a], instance.nodes[cur]);
    }
  }
};

Planner::Planner(PlannerConfig config) {
  std::shared_ptr<const PolicyRegistry> registry = planner_registry(config);
  validate(config, *registry);
  state_ = std::make_unique<State>(std::move(config), std::move(registry));
}

Planner::~Planner() = default;
Planner::Planner(Planner&&) noexcept = default;
Planner& Planner::operator=(Planner&&) noexcept = default;

void Planner::integrate(const LaserScan& scan, const Pose& sensor_pose) {
  if (state_->config.sensor.kind != SensorKind::Laser)
    throw InputError("scan: a laser scan needs a 2D planner (sensor.type: laser)");
  state_->belief->integrate(laser_scan_view(*state_->region, sensor_pose, scan, state_->config.sensor.laser));
}

void Planner::integrate(const DepthImage& depth, const Pose& sensor_pose) {
  if (state_->config.sensor.kind != SensorKind::DepthCamera)
    throw InputError("depth: a depth image needs a 3D planner (sensor.type: depth_camera)");
  state_->belief->integrate(depth_image_view(*state_->region, sensor_pose, state_->config.sensor.camera, depth));
}

void Planner::integrate(const PointCloud& cloud, const Pose& sensor_pose) {
  if (state_->config.sensor.kind != SensorKind::DepthCamera)
    throw InputError("cloud: a point cloud needs a 3D planner (sensor.type: depth_camera)");
  state_->belief->integrate(point_cloud_view(*state_->region, sensor_pose, state_->config.sensor.camera, cloud));
}

void Planner::set_belief(const OccupancyGridMap& map) {
  State& s = *state_;
  if (s.config.grid.volumetric()) throw InputError("map: an occupancy grid map needs a 2D planner");
  if (map.width < 1 || map.height < 1) throw InputError("map: width and height must be at least 1");
  if (!(map.resolution > 0) || !std::isfinite(map.resolution)) throw InputError("map.resolution: must be positive");
  if (map.data.size() != static_cast<std::size_t>(map.width) * static_cast<std::size_t>(map.height))
    throw InputError("map.data: " + std::to_string(map.data.size()) + " cells for a " + std::to_string(map.width) +
                     " x " + std::to_string(map.height) + " map");
  GridGeometry grid;
  grid.width = map.width;
  grid.height = map.height;
  grid.resolution = map.resolution;
  grid.origin_x = map.origin_x;
  grid.origin_y = map.origin_y;
  const bool rebased = !grid.same_placement(s.config.grid);
  if (!rebased) return s.belief->assign_levels(map.data, "map.data");  // unchanged if the data is refused
  if (!s.config.outside.empty())
    throw InputError("map: its grid differs from the planner's, which has outside cells of its own");
  auto belief = std::make_shared<EvidenceGrid>(grid, s.config.episode.belief);
  belief->assign_levels(map.data, "map.data");  // refused data leaves the planner on its old grid
  s.config.grid = grid;
  s.region = make_region(grid, {});
  s.travel_grid.reset();
  s.belief = std::move(belief);
  if (!s.candidates.empty()) s.build_instance();
}

void Planner::set_candidates(std::vector<Pose> poses) {
  State& s = *state_;
  if (poses.empty()) throw InputError("candidates: at least one candidate is needed");
  if (poses.size() > std::numeric_limits<int>::max() / 2) throw InputError("candidates: too many");
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Pose& p = poses[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) || !std::isfinite(p.heading) ||
        !std::isfinite(p.pitch) || !std::isfinite(p.roll))
      throw InputError("candidates: pose " + std::to_string(i) + " is not finite");
    if (p.frame >= 0) throw InputError("candidates: pose " + std::to_string(i) + " names a recorded frame");
    if (s.config.episode.travel_known == TravelKnown::Belief && !inside(s.config.grid, p))
      throw InputError("candidates: pose " + std::to_string(i) +
                       " lies outside the grid, where belief travel has no route");
  }
  s.candidates = std::move(poses);
  s.visited.assign(s.candidates.size(), 0);
  s.build_instance();
  s.new_policy();
}

const std::vector<Pose>& Planner::sample_candidates(int count, std::uint64_t seed) {
  if (count < 1) throw InputError("candidates: count must be at least 1");
  const State& s = *state_;
  // Known free cells are where candidates may stand; the known occupied ones are what 3D views aim at.
  World known;
  known.geometry = s.config.grid;
  known.source = "the planner's belief";
  known.cells.resize(known.geometry.size());
  std::size_t free = 0;
  for (std::uint32_t i = 0; i < known.cells.size(); ++i) {
    const BeliefClass c = s.belief->classify(i);
    known.cells[i] = c == BeliefClass::Free       ? CellState::Free
                     : c == BeliefClass::Occupied ? CellState::Occupied
                                                  : CellState::Outside;
    free += c == BeliefClass::Free;
  }
  if (free == 0)
    throw InputError("candidates: the belief has no known free cell to place candidates in (integrate a scan first)");
  set_candidates(sample_nodes(known, count, seed));
  return s.candidates;
}

void Planner::mark_visited(int index, bool visited) {
  if (index < 0 || static_cast<std::size_t>(index) >= state_->candidates.size())
    throw InputError("candidates: no candidate " + std::to_string(index));
  state_->visited[static_cast<std::size_t>(index)] = visited ? 1 : 0;
}

ViewChoice Planner::next_view(const Pose& current_pose, double budget_left, int steps_left, double travelled) {
  State& s = *state_;
  if (s.candidates.empty()) throw InputError("candidates: none set (set_candidates or sample_candidates first)");
  const EpisodeConfig& ec = s.config.episode;
  if (steps_left < 1 || steps_left > ec.horizon)
    throw InputError("steps_left: must be in [1, " + std::to_string(ec.horizon) + "] (the horizon T)");
  if (std::isnan(budget_left) || budget_left < 0) throw InputError("budget_left: must be >= 0");
  if (std::isinf(ec.budget) != std::isinf(budget_left))
    throw InputError(std::isinf(ec.budget) ? "budget_left: the budget is unbounded, pass +inf"
                                           : "budget_left: must be finite with a finite budget");
  if (budget_left > ec.budget) throw InputError("budget_left: more than the budget B");
  const bool given = travelled >= 0;
  if (!std::isfinite(travelled) && given) throw InputError("travelled: must be finite");
  double cost = 0.0;
  if (std::isinf(ec.budget)) {
    cost = given ? travelled : 0.0;
  } else {
    cost = ec.budget - budget_left;
    if (given) {
      if (std::abs(travelled - cost) > 1e-9 * std::max(1.0, ec.budget))
        throw InputError("travelled: must equal the budget B minus budget_left");
      cost = travelled;  // exact, where B − budget_left may differ from it in the last bit
    }
  }

  if (ec.travel_known == TravelKnown::Belief) {
    if (!inside(s.config.grid, current_pose))
      throw InputError("current_pose: outside the grid, where belief travel has no route");
    for (std::size_t i = 0; i < s.candidates.size(); ++i)  // a re-basing set_belief may have moved the grid
      if (!inside(s.config.grid, s.candidates[i]))
        throw InputError("candidates: pose " + std::to_string(i) +
                         " lies outside the grid, where belief travel has no route");
  }
  s.place_current(current_pose);
  const int current = static_cast<int>(s.candidates.size());
  Episode episode(s.instance, ec, std::move(*s.belief), current);  // the cells keep their memory
  episode.swap_travel_grid(s.travel_grid, s.travel_grid_revision);
  for (std::size_t i = 0; i < s.visited.size(); ++i) episode.visited[i] = s.visited[i];
  episode.cost = cost;
  episode.step = ec.horizon - steps_left;

  ViewChoice out;
  out.policy = s.config.policy;
  const std::size_t n = s.candidates.size();
  out.feasible.assign(n, 0);
  out.scores.assign(n, std::numeric_limits<double>::quiet_NaN());
  out.metrics.resize(n);
  // Each candidate's gains fill its own slot of the episode's cache (Episode::gain), so the walks may run
  // side by side; the first call outside syncs the cache with the belief's revision.
  if (n > 0) episode.gain(0);
  parallel_for(n, resolve_threads(s.config.threads), [&](std::size_t i) {
    const GainVector& gains = episode.gain(static_cast<int>(i));
    out.metrics[i].assign(gains.begin(), gains.end());
  });
  const std::vector<int> feasible = episode.feasible_actions();
  try {
    if (!feasible.empty()) {
      out.index = s.policy->select(episode, feasible, s.rng);
      const std::vector<double>& scores = s.policy->last_scores();
      for (std::size_t k = 0; k < feasible.size(); ++k) {
        out.feasible[static_cast<std::size_t>(feasible[k])] = 1;
        if (scores.size() == feasible.size()) out.scores[static_cast<std::size_t>(feasible[k])] = scores[k];
      }
      out.route = episode.planned_route(out.index);  // on the belief, before it moves back
    }
  } catch (...) {
    *s.belief = std::move(episode.belief);
    episode.swap_travel_grid(s.travel_grid, s.travel_grid_revision);
    throw;
  }
  *s.belief = std::move(episode.belief);
  episode.swap_travel_grid(s.travel_grid, s.travel_grid_revision);
  if (out.index >= 0) {
    out.pose = s.candidates[static_cast<std::size_t>(out.index)];
    s.visited[static_cast<std::size_t>(out.index)] = 1;
  }
  return out;
}

const EvidenceGrid& Planner::belief() const { return *state_->belief; }
std::shared_ptr<const void> Planner::belief_handle() const { return state_->belief; }
const std::vector<Pose>& Planner::candidates() const { return state_->candidates; }
const std::vector<std::uint8_t>& Planner::visited() const { return state_->visited; }
const PlannerConfig& Planner::config() const { return state_->config; }

}  // namespace explore
