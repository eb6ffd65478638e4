#include "explore/episode/episode.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include "explore/core/error.h"
#include "explore/core/memory.h"
#include "explore/core/rng.h"
#include "explore/episode/policy.h"

namespace explore {

void validate(const EpisodeConfig& c) {
  if (!(c.budget > 0)) throw InputError("budget: must be positive (use .inf for no budget)");
  if (c.horizon < 1) throw InputError("horizon: must be at least 1");
  if (c.horizon > 100000) throw InputError("horizon: at most 100000 steps supported");
  validate(c.belief, "belief.");
}

Episode::Episode(const ProblemInstance& inst, const EpisodeConfig& cfg)
    : instance(inst),
      config(cfg),
      belief(inst.world->geometry, cfg.belief),
      coverage(inst),
      visited(inst.nodes.size(), 0),
      gain_(inst.nodes.size()),
      gain_current_(inst.nodes.size(), 0) {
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
      gain_current_(inst.nodes.size(), 0) {
  if (!belief.geometry().same_placement(inst.world->geometry))
    throw std::logic_error("Episode: the belief's grid is not the instance's grid");
  path.push_back(current);
  visited.at(static_cast<std::size_t>(current)) = 1;
  gain_revision_ = belief.revision();
}

void Episode::sync_gain_revision() const {
  if (gain_revision_ == belief.revision()) return;
  std::fill(gain_current_.begin(), gain_current_.end(), 0);  // changed outside apply(): nothing is known
  gain_revision_ = belief.revision();
}

const GainVector& Episode::gain(int n) const {
  sync_gain_revision();
  if (!gain_current_[n]) {
    gain_[n] = evaluate_gain(belief, instance.views[n]);
    gain_current_[n] = 1;
  }
  return gain_[n];
}

std::vector<int> Episode::feasible_actions() const {
  std::vector<int> out;
  const double left = remaining_budget();
  const int cur = current();
  for (int a = 0; a < static_cast<int>(instance.nodes.size()); ++a)
    if (!visited[a] && instance.distance(cur, a) <= left && reachable(instance.distance(cur, a))) out.push_back(a);
  return out;
}

double Episode::apply(int a) {
  cost += instance.distance(current(), a);
  path.push_back(a);
  visited[a] = 1;
  ++step;
  const bool cache_was_current = gain_revision_ == belief.revision();
  belief.integrate(instance.views[a]);
  if (cache_was_current && !instance.view_boxes.empty()) {
    // Only views whose cells can share a cell with view a may have changed.
    const CellBox& changed = instance.view_boxes[a];
    for (std::size_t n = 0; n < gain_current_.size(); ++n)
      if (gain_current_[n] && instance.view_boxes[n].overlaps(changed)) gain_current_[n] = 0;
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
  result.diagnostics = policy.diagnostics();
  return result;
}

}  // namespace explore
