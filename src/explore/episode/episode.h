#pragma once
// Running one policy on one instance for up to T steps within the travel budget B.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "explore/belief.h"
#include "explore/episode_config.h"
#include "explore/episode/instance.h"
#include "explore/episode/metric_bits.h"
#include "explore/gain/info_gain.h"

namespace explore {

/// The state a policy decides on. Non-clairvoyant policies must read only `belief`, `path`, `cost`,
/// `step`, travel_cost() and the instance's node poses and views (geometry); `coverage` is the ground
/// truth, for the clairvoyant reference policies (greedy, oracle) only.
struct Episode {
  Episode(const ProblemInstance& instance, const EpisodeConfig& config);
  /// An episode picked up from outside (the online planner, api/planner.cpp): `belief` as it stands
  /// (built on the instance's grid), the robot at node `current`, which counts as visited. Nothing is
  /// sensed and nothing counts as covered.
  Episode(const ProblemInstance& instance, const EpisodeConfig& config, EvidenceGrid belief, int current);

  const ProblemInstance& instance;
  const EpisodeConfig& config;
  EvidenceGrid belief;
  CoverageTracker coverage;
  std::vector<int> path;              ///< visited nodes, path[0] = start
  std::vector<std::uint8_t> visited;  ///< per node
  double cost = 0.0;                  ///< path length so far
  int step = 0;                       ///< actions taken so far
  /// travel.known: belief only: the route driven in each step (node pose, cell centres, node pose), and
  /// whether the robot stopped on its way, out of budget or with no way left on its belief; a stranded
  /// robot has no feasible action, and its last route ends where it stopped.
  std::vector<std::vector<Pose>> routes;
  bool stranded = false;

  int current() const { return path.back(); }
  double remaining_budget() const { return config.budget - cost; }
  /// What the robot expects travel from the current node to node `a` to cost: the instance's distance
  /// with travel.known: truth; with travel.known: belief the geodesic cost through the cells its belief
  /// does not hold occupied and it has not bumped into (+inf beyond the remaining budget, or for a node
  /// the ground truth does not connect: the node set is known to lie in the robot's free space).
  double travel_cost(int a) const;
  /// A_feas(s): unvisited nodes reachable (a finite travel cost) within the remaining budget, ascending index.
  std::vector<int> feasible_actions() const;
  /// The route the robot plans from the current node to node `a`, as apply() would start to drive it:
  /// with travel.known: belief the current node's pose, the centres of the cells of one shortest route on
  /// its belief, then a's pose (empty when no route fits in the budget left); with travel.known: truth
  /// the straight segment {current pose, a's pose}. Cost: one search with belief travel.
  std::vector<Pose> planned_route(int a) const;
  /// Per node of `nodes`: the share of the cells on the way from the current node to it that the belief
  /// has never measured (the risk of a detour). With travel.known: belief the cells of one shortest route
  /// on the belief, as travel_cost() prices it (NaN where that is +inf); otherwise the cells of the
  /// straight segment. 0 for the current node itself. Cost: one search with belief travel.
  std::vector<double> unknown_route_shares(const std::vector<int>& nodes) const;
  /// The online planner picks up one episode per decision; it keeps the travel grid (belief travel)
  /// between them, swapping its kept grid in before deciding and out after. `revision` is the belief
  /// revision the grid reflects; a grid of another geometry must not be swapped in.
  void swap_travel_grid(std::optional<TravelGrid>& grid, std::uint64_t& revision) {
    std::swap(travel_grid_, grid);
    std::swap(travel_grid_revision_, revision);
  }
  /// Moves to node `a` (must be feasible), senses there, updates belief and coverage; returns the reward
  /// ΔF(a | s) / F(V). With travel.known: belief the robot drives the route planned on its belief, cell by
  /// cell; where the ground truth blocks the next step it learns which cells around it are blocked (a
  /// bumper or short-range sensor, not the mapping sensor) and replans. The cost is what it drove. If the
  /// budget runs out on the way, or no way is left, it stops there: `stranded`, reward 0, nothing sensed.
  double apply(int a);

  /// evaluate_gain(belief, view of node n), kept between steps while no belief update could have
  /// changed it (the views' cell boxes do not overlap): the same values, computed once per change.
  const GainVector& gain(int n) const;
  /// gain(n)[metric], computing only that metric when the node's gains are stale (a heuristic's walk).
  double gain(int n, int metric) const;

 private:
  void sync_gain_revision() const;
  /// travel.known: belief: the cell of node n, the cells the robot may plan through, and the drive of apply.
  std::uint32_t node_cell(int n) const;
  /// The cells the robot may plan through: not occupied on its belief, not bumped into.
  TravelGrid& travel_grid() const;
  bool open_for_travel(std::uint32_t cell) const;
  double drive_to(int a);

  std::vector<std::uint8_t> blocked_;  ///< per cell, belief travel: bumped into (empty until the first contact)
  mutable std::optional<TravelGrid> travel_grid_;   ///< built on first use, then kept in step with the belief
  mutable std::uint64_t travel_grid_revision_ = 0;  ///< the belief revision travel_grid_ reflects
  mutable std::vector<double> belief_costs_;        ///< travel_cost per node for belief_costs_key_
  mutable std::pair<int, std::uint64_t> belief_costs_key_{-1, 0};  ///< (path length, belief revision) they are for

  mutable std::vector<GainVector> gain_;
  /// per node: bit k set when gain_[n][k] is up to date (all set: the whole vector)
  mutable std::vector<MetricBits<kMetricCount>> gain_current_;
  mutable std::uint64_t gain_revision_ = 0;  ///< the belief revision gain_current_ refers to
};

class Policy;

struct Snapshot {
  int step = 0;
  std::vector<float> probability;         ///< belief occupancy per cell after `step` actions
  std::vector<int> path;                  ///< path after `step` actions
  std::vector<std::vector<Pose>> routes;  ///< Episode::routes after `step` actions (travel.known: belief)
};

struct EpisodeResult {
  std::vector<int> path;
  std::vector<double> step_reward;        ///< ΔF / F(V) of each step 1..T (0 once no action is feasible)
  std::vector<double> cumulative_reward;  ///< after each step 1..T (held constant once no action is feasible)
  std::vector<double> cumulative_cost;    ///< path length after each step 1..T
  std::vector<std::vector<Pose>> routes;  ///< Episode::routes at the end (travel.known: belief; else empty)
  /// Episode::stranded at the end: the robot stopped on its way (travel.known: belief only)
  bool stranded = false;
  std::vector<Snapshot> snapshots;
  /// The policy's per-decision numbers (Policy::diagnostics()), e.g. the hallucinating oracle's "ess".
  std::vector<std::pair<std::string, std::vector<double>>> diagnostics;
};

/// Bytes of the worlds plus `concurrent` running episodes on the largest of them (and `snapshots` stored
/// beliefs).
double episode_memory_bytes(const std::vector<std::shared_ptr<const World>>& worlds, std::size_t concurrent,
                            std::size_t snapshots);

/// Refuses (InputError naming `what`) a run whose episode_memory_bytes would not fit in memory
/// (core/memory.h).
void require_memory_for_episodes(const std::vector<std::shared_ptr<const World>>& worlds, std::size_t concurrent,
                                 std::size_t snapshots, const std::string& what);

/// Watches an episode as run_episode plays it (the HTML report's trace, eval/episode_trace.h): it sees
/// each decision before its action is applied and each state after a scan. It must not change the
/// episode, so a watched episode plays exactly as an unwatched one.
class EpisodeObserver {
 public:
  virtual ~EpisodeObserver() = default;
  /// After the start scan, then after each action's scan (steps where nothing was feasible are not states).
  virtual void on_state(const Episode& episode) = 0;
  /// `policy` chose `chosen` from `feasible` in the current state; its last_scores() are the scores behind it.
  virtual void on_decision(const Episode& episode, const std::vector<int>& feasible, const Policy& policy,
                           int chosen) = 0;
};

/// Runs `policy` from the start node for `config.horizon` steps or until no action is feasible. The
/// policy's random choices come from `seed`. Snapshots are taken after each step listed in
/// `snapshot_steps` (0 = the belief after the start scan). `observer`, if any, watches every step.
EpisodeResult run_episode(const ProblemInstance& instance, Policy& policy, const EpisodeConfig& config,
                          std::uint64_t seed, const std::vector<int>& snapshot_steps = {},
                          EpisodeObserver* observer = nullptr);

}  // namespace explore
