#include "explore/episode/episode.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <utility>

#include "explore/error.h"
#include "explore/core/memory.h"
#include "explore/core/rng.h"
#include "explore/episode/policy.h"
#include "explore/sensor/traversal.h"

namespace explore {

void validate(const EpisodeConfig& c) {
  if (!(c.budget > 0)) throw InputError("budget: must be positive (use .inf for no budget)");
  if (c.horizon < 1) throw InputError("horizon: must be at least 1");
  if (c.horizon > 100000) throw InputError("horizon: at most 100000 steps supported");
  validate(c.belief, "belief.");
  if (!(c.travel_inflation >= 0) || !std::isfinite(c.travel_inflation))
    throw InputError("travel.inflation: must be a finite number of metres, at least 0");
}

Episode::Episode(const ProblemInstance& inst, const EpisodeConfig& cfg)
    : instance(inst),
      config(cfg),
      belief(inst.world->geometry, cfg.belief),
      coverage(inst),
      visited(inst.nodes.size(), 0),
      gain_(inst.nodes.size()),
      gain_current_(inst.nodes.size()) {
  path.push_back(0);
  visited[0] = 1;
  belief.integrate(inst.views[0]);
  gain_revision_ = belief.revision();
  coverage.add(0);
}

Episode::Episode(const ProblemInstance& inst, const EpisodeConfig& cfg, EvidenceGrid grid, int current)
    : instance(inst),
      config(cfg),
      belief(std::move(grid)),
      coverage(inst),
      visited(inst.nodes.size(), 0),
      gain_(inst.nodes.size()),
      gain_current_(inst.nodes.size()) {
  if (!belief.geometry().same_placement(inst.world->geometry))
    throw std::logic_error("Episode: the belief's grid is not the instance's grid");
  path.push_back(current);
  visited.at(static_cast<std::size_t>(current)) = 1;
  gain_revision_ = belief.revision();
}

void Episode::sync_gain_revision() const {
  if (gain_revision_ == belief.revision()) return;
  for (auto& bits : gain_current_) bits.clear();  // changed outside apply(): nothing is known
  gain_revision_ = belief.revision();
}

const GainVector& Episode::gain(int n) const {
  sync_gain_revision();
  if (!gain_current_[n].all()) {
    gain_[n] = evaluate_gain(belief, instance.views[n]);
    gain_current_[n].set_all();
  }
  return gain_[n];
}

double Episode::gain(int n, int metric) const {
  if (metric < 0 || metric >= kMetricCount)
    throw std::out_of_range("Episode::gain: no metric " + std::to_string(metric));
  sync_gain_revision();
  if (!gain_current_[n].test(metric)) {
    gain_[n][metric] = evaluate_metric(belief, instance.views[n], metric);
    gain_current_[n].set(metric);
  }
  return gain_[n][metric];
}

std::uint32_t Episode::node_cell(int n) const {
  const GridGeometry& g = instance.world->geometry;
  const Pose& p = instance.nodes[static_cast<std::size_t>(n)];
  int cx, cy, cz = 0;
  const bool inside = g.volumetric() ? g.cell_of(p.x, p.y, p.z, cx, cy, cz) : g.cell_of(p.x, p.y, cx, cy);
  if (!inside) throw std::logic_error("Episode: node outside the grid");
  return g.index(cx, cy, cz);
}

bool Episode::open_for_travel(std::uint32_t cell) const {
  return belief.classify(cell) != BeliefClass::Occupied && (blocked_.empty() || !blocked_[cell]);
}

TravelGrid& Episode::travel_grid() const {
  const auto cells = static_cast<std::uint32_t>(instance.world->geometry.size());
  if (!travel_grid_ || travel_grid_revision_ != belief.revision()) {
    std::vector<std::uint8_t> mask(cells);
    for (std::uint32_t c = 0; c < cells; ++c) mask[c] = open_for_travel(c);
    if (!travel_grid_)
      travel_grid_.emplace(instance.world->geometry, mask, config.travel_inflation);
    else  // a belief changed from outside (the online planner's); apply() keeps it current after its own scans
      travel_grid_->assign_traversable(mask);
  }
  travel_grid_revision_ = belief.revision();
  return *travel_grid_;
}

double Episode::travel_cost(int a) const {
  const int cur = current();
  if (config.travel_known == TravelKnown::Truth) return instance.distance(cur, a);
  if (stranded) return std::numeric_limits<double>::infinity();
  const std::pair<int, std::uint64_t> key{static_cast<int>(path.size()), belief.revision()};
  if (belief_costs_key_ != key) {
    // One search per state, to every unvisited node the ground truth connects, within the budget left.
    std::vector<int> wanted;
    std::vector<std::uint32_t> cells;
    for (int n = 0; n < static_cast<int>(instance.nodes.size()); ++n)
      if (!visited[n] && reachable(instance.distance(cur, n))) wanted.push_back(n), cells.push_back(node_cell(n));
    const std::uint32_t from = node_cell(cur);
    const std::vector<double> costs = travel_grid().costs(from, cells, remaining_budget());
    belief_costs_.assign(instance.nodes.size(), std::numeric_limits<double>::infinity());
    for (std::size_t k = 0; k < wanted.size(); ++k)
      belief_costs_[static_cast<std::size_t>(wanted[k])] =
          cells[k] == from ? explore::distance(instance.nodes[cur], instance.nodes[wanted[k]]) : costs[k];
    belief_costs_key_ = key;
  }
  return belief_costs_[static_cast<std::size_t>(a)];
}

std::vector<int> Episode::feasible_actions() const {
  std::vector<int> out;
  if (stranded) return out;
  const double left = remaining_budget();
  for (int a = 0; a < static_cast<int>(instance.nodes.size()); ++a) {
    if (visited[a]) continue;
    const double d = travel_cost(a);
    if (d <= left && reachable(d)) out.push_back(a);
  }
  return out;
}

namespace {

/// Where a route passes through cell c: its centre (z = 0 on a 2D grid).
Pose cell_centre(const GridGeometry& g, std::uint32_t c) {
  int cx, cy, cz;
  g.coords(c, cx, cy, cz);
  return Pose{g.cell_center_x(cx), g.cell_center_y(cy), g.volumetric() ? g.cell_center_z(cz) : 0.0};
}

}  // namespace

std::vector<Pose> Episode::planned_route(int a) const {
  const Pose& from = instance.nodes[static_cast<std::size_t>(current())];
  const Pose& to = instance.nodes[static_cast<std::size_t>(a)];
  if (config.travel_known == TravelKnown::Truth) return {from, to};
  if (stranded) return {};
  const GridGeometry& g = instance.world->geometry;
  // The same search and slack as drive_to's first one.
  const std::vector<std::uint32_t> cells =
      travel_grid().route(node_cell(current()), node_cell(a), remaining_budget() + g.resolution);
  if (cells.empty()) return {};
  std::vector<Pose> route = {from};
  for (std::size_t k = 1; k + 1 < cells.size(); ++k) route.push_back(cell_centre(g, cells[k]));
  route.push_back(to);
  return route;
}

std::vector<double> Episode::unknown_route_shares(const std::vector<int>& nodes) const {
  const GridGeometry& g = instance.world->geometry;
  const int cur = current();
  std::vector<double> out(nodes.size(), 0.0);
  if (config.travel_known == TravelKnown::Belief) {
    if (stranded) return std::vector<double>(nodes.size(), std::numeric_limits<double>::quiet_NaN());
    std::vector<std::uint8_t> unknown(g.size());
    for (std::uint32_t c = 0; c < unknown.size(); ++c) unknown[c] = !belief.measured(c);
    std::vector<std::uint32_t> cells;
    for (int n : nodes) cells.push_back(node_cell(n));
    return travel_grid().route_shares(node_cell(cur), cells, remaining_budget(), unknown);
  }
  const Pose& from = instance.nodes[static_cast<std::size_t>(cur)];
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const Pose& to = instance.nodes[static_cast<std::size_t>(nodes[k])];
    const double length = explore::distance(from, to);
    if (nodes[k] == cur || !(length > 0)) continue;
    std::size_t cells = 0, hits = 0;
    bool first = true;  // the robot's own cell is not on the way, as on a route
    auto count = [&](std::uint32_t c) {
      if (!first) ++cells, hits += !belief.measured(c);
      first = false;
    };
    const double dx = (to.x - from.x) / length, dy = (to.y - from.y) / length;
    if (g.volumetric())
      traverse_ray_3d(g, from.x, from.y, from.z, dx, dy, (to.z - from.z) / length, length,
                      [&](int cx, int cy, int cz, double) { return count(g.index(cx, cy, cz)), true; });
    else
      traverse_ray(g, from.x, from.y, dx, dy, length, [&](int cx, int cy) { return count(g.index(cx, cy)), true; });
    out[k] = cells > 0 ? static_cast<double>(hits) / static_cast<double>(cells) : 0.0;
  }
  return out;
}

double Episode::drive_to(int a) {
  const GridGeometry& g = instance.world->geometry;
  const World& truth = *instance.world;
  const Pose& start = instance.nodes[static_cast<std::size_t>(current())];
  const std::uint32_t goal = node_cell(a);
  std::uint32_t at = node_cell(current());
  std::vector<Pose> route = {start};
  auto centre = [&](std::uint32_t c) { return cell_centre(g, c); };
  const double left = remaining_budget();
  double driven = 0.0;  // cells, summed in driving order as the search sums them
  bool arrived = at == goal;
  std::vector<std::uint32_t> passed;
  const std::vector<std::array<int, 3>> footprint = inflation_disc(g, config.travel_inflation);
  while (!arrived) {
    // The slack lets the search reach a goal the feasibility check, in metres, just admitted.
    const std::vector<std::uint32_t> cells = travel_grid().route(at, goal, left - driven * g.resolution + g.resolution);
    if (cells.empty()) break;  // no way left on the belief within the budget
    bool bumped = false;
    for (std::size_t k = 1; k < cells.size() && !bumped; ++k) {
      const double length = step_cells(g, at, cells[k], passed);
      bool clear = true;
      for (std::uint32_t c : passed) clear &= truth.cells[c] == CellState::Free;
      // The robot's footprint (travel.inflation) at the next cell must be clear of the truth as well.
      if (footprint.size() > 1)
        for_each_in_disc(g, cells[k], footprint, [&](std::uint32_t c) { clear &= truth.cells[c] == CellState::Free; });
      if (clear) {
        if ((driven + length) * g.resolution > left) break;  // the budget ends before the next cell
        driven += length;
        at = cells[k];
        route.push_back(centre(at));
        continue;
      }
      // Contact: the robot learns every blocked cell next to it, then replans from where it is.
      if (blocked_.empty()) blocked_.assign(g.size(), 0);
      int cx, cy, cz;
      g.coords(at, cx, cy, cz);
      for (int dz = g.volumetric() ? -1 : 0; dz <= (g.volumetric() ? 1 : 0); ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
            if (g.contains(cx + dx, cy + dy, cz + dz)) {
              const std::uint32_t c = g.index(cx + dx, cy + dy, cz + dz);
              if (truth.cells[c] != CellState::Free) blocked_[c] = 1, travel_grid_->set_traversable(c, false);
            }
      // With a footprint: also what it touched around the next cell (farther than the radius from where
      // it is, which was clear, so the robot's own cell stays open).
      if (footprint.size() > 1)
        for_each_in_disc(g, cells[k], footprint, [&](std::uint32_t c) {
          if (truth.cells[c] != CellState::Free) blocked_[c] = 1, travel_grid_->set_traversable(c, false);
        });
      bumped = true;
    }
    if (!bumped) {
      arrived = at == goal;
      break;
    }
  }
  if (arrived) {
    route.back() = instance.nodes[static_cast<std::size_t>(a)];
    if (route.size() == 1) route.push_back(instance.nodes[static_cast<std::size_t>(a)]);
  }
  routes.push_back(std::move(route));
  if (!arrived) stranded = true;
  // A node in the robot's own cell is its Euclidean distance away, as in the distance table.
  if (arrived && driven == 0.0) return explore::distance(start, instance.nodes[static_cast<std::size_t>(a)]);
  return driven * g.resolution;
}

double Episode::apply(int a) {
  if (config.travel_known == TravelKnown::Belief) {
    cost += drive_to(a);
    if (stranded) {
      ++step;
      return 0.0;
    }
  } else {
    cost += instance.distance(current(), a);
  }
  path.push_back(a);
  visited[a] = 1;
  ++step;
  const bool cache_was_current = gain_revision_ == belief.revision();
  const bool travel_grid_was_current = travel_grid_ && travel_grid_revision_ == belief.revision();
  belief.integrate(instance.views[a]);
  if (travel_grid_was_current) {
    // A scan changes the class of the cells it measures only: those are brought up to date now, instead
    // of a pass over the whole map before the next search (most of a large map's per-step upkeep).
    const auto update = [this](std::uint32_t c) { travel_grid_->set_traversable(c, open_for_travel(c)); };
    instance.views[a].for_each_measured(update, update);
    travel_grid_revision_ = belief.revision();
  }
  if (cache_was_current && !instance.view_boxes.empty()) {
    // Only views whose cells can share a cell with view a may have changed.
    const CellBox& changed = instance.view_boxes[a];
    for (std::size_t n = 0; n < gain_current_.size(); ++n)
      if (gain_current_[n].any() && instance.view_boxes[n].overlaps(changed)) gain_current_[n].clear();
    gain_revision_ = belief.revision();
  }
  return static_cast<double>(coverage.add(a)) / static_cast<double>(instance.coverable);
}

namespace {

double largest_world(const std::vector<std::shared_ptr<const World>>& worlds) {
  double largest = 0;
  for (const auto& w : worlds) largest = std::max(largest, static_cast<double>(w->cells.size()));
  return largest;
}

}  // namespace

double episode_memory_bytes(const std::vector<std::shared_ptr<const World>>& worlds, std::size_t concurrent,
                            std::size_t snapshots) {
  double held = 0;
  for (const auto& w : worlds) held += static_cast<double>(w->cells.size());
  const double largest = largest_world(worlds);
  return held + static_cast<double>(concurrent) * kEpisodeBytesPerCell * largest +
         static_cast<double>(snapshots) * 4.0 * largest;
}

void require_memory_for_episodes(const std::vector<std::shared_ptr<const World>>& worlds, std::size_t concurrent,
                                 std::size_t snapshots, const std::string& what) {
  const double bytes = episode_memory_bytes(worlds, concurrent, snapshots), largest = largest_world(worlds);
  char detail[160];
  std::snprintf(detail, sizeof detail, "%zu worlds of up to %.0f cells, %zu episodes at a time at %.0f bytes per cell",
                worlds.size(), largest, concurrent, kEpisodeBytesPerCell);
  require_memory(bytes, what, detail, "use fewer threads, a coarser world.resolution or a smaller world");
}

EpisodeResult run_episode(const ProblemInstance& instance, Policy& policy, const EpisodeConfig& config,
                          std::uint64_t seed, const std::vector<int>& snapshot_steps, EpisodeObserver* observer) {
  Episode ep(instance, config);
  Rng rng(seed);
  EpisodeResult result;
  auto maybe_snapshot = [&] {
    if (std::find(snapshot_steps.begin(), snapshot_steps.end(), ep.step) == snapshot_steps.end()) return;
    Snapshot s;
    s.step = ep.step;
    s.path = ep.path;
    s.routes = ep.routes;
    s.probability.reserve(ep.belief.cells().size());
    for (const auto& c : ep.belief.cells()) s.probability.push_back(c.p);
    result.snapshots.push_back(std::move(s));
  };
  maybe_snapshot();
  if (observer) observer->on_state(ep);
  double total = 0.0;
  bool stuck = false;
  for (int t = 1; t <= config.horizon; ++t) {
    double reward = 0.0;
    if (!stuck) {
      const std::vector<int> feasible = ep.feasible_actions();
      if (feasible.empty()) {
        stuck = true;
      } else {
        const int a = policy.select(ep, feasible, rng);
        if (!std::binary_search(feasible.begin(), feasible.end(), a))
          throw std::logic_error("policy " + policy.name() + " chose an infeasible action");
        if (observer) observer->on_decision(ep, feasible, policy, a);
        reward = ep.apply(a);
        total += reward;
        if (observer) observer->on_state(ep);
      }
    }
    if (stuck) ++ep.step;  // time passes; nothing is sensed
    result.step_reward.push_back(reward);
    result.cumulative_reward.push_back(total);
    result.cumulative_cost.push_back(ep.cost);
    maybe_snapshot();
  }
  result.path = ep.path;
  result.routes = ep.routes;
  result.stranded = ep.stranded;
  result.diagnostics = policy.diagnostics();
  return result;
}

}  // namespace explore
