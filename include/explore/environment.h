#pragma once
// explore::Environment, the step-by-step simulator for learning researchers: the instances of a
// configuration (the same worlds, node sets and seeds as `explore eval`), one episode at a time, with
// the learned policy's features, the true marginal coverage of every action and, on request, the
// clairvoyant oracle's Q. The Python module's explore.Env is a thin layer over it (docs/PYTHON.md).
//
//   explore::Environment env({"configs/quickstart.yaml"});
//   env.reset(0);                                          // instance 0 of the dev split
//   while (!env.terminated() && !env.truncated())
//     env.step(env.policy_action("average_entropy"));      // or any feasible node of observe().action_mask
//
// Policies written outside the library (a Python function) register with register_callback_policy and
// are then evaluated beside the built-in ones by explore::run_evaluation, as "callback:NAME".
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "explore/belief.h"
#include "explore/geometry.h"
#include "explore/error.h"
#include "explore/sensors.h"
#include "explore/grid.h"
#include "explore/policy_plugin.h"

namespace explore {

struct EnvironmentOptions {
  std::string config_path;             ///< a configuration file; empty = every default
  std::vector<std::string> overrides;  ///< KEY=VALUE, as --set
  std::string split = "dev";           ///< the split the instances come from: "dev" or "test"
  int threads = -1;                    ///< −1: the configuration's `threads` (world building, the prior pool)
  /// Also compute the three neighbourhood features (nearby_gain_share, nearby_count_share,
  /// gain_rate_rel), which compare every pair of feasible nodes: O(feasible²) per observation, more
  /// than an episode step costs at |A| = 300. Off: they are 0, as for the models trained without them
  /// (train.features: legacy16, the default).
  bool neighbourhood_features = false;
  /// Also compute the four features of the way and the frontier (route_detour, route_unknown_share,
  /// frontier_distance, frontier_faced): with belief travel one more search of the belief, and a frontier
  /// search, per observation. Off: they are 0, as for the models trained without them.
  bool route_features = false;
};

/// What a policy may see at one state: no ground truth.
struct Observation {
  int step = 0;                           ///< actions taken so far (0 … T)
  int horizon = 0;                        ///< T
  int current = 0;                        ///< the node the robot is at
  Pose pose;                              ///< its pose
  double budget = 0.0;                    ///< B (+inf: unbounded)
  double travelled = 0.0;                 ///< path length so far
  double budget_left = 0.0;               ///< B − travelled
  std::vector<std::uint8_t> action_mask;  ///< per node: 1 if feasible (unvisited, reachable within the budget left)
  /// nodes × feature_names().size(), row-major: ExpLOre's features of each feasible node (the learned
  /// policy's inputs, learn/features.h); rows of infeasible nodes are 0. Empty when not asked for.
  std::vector<float> features;
  /// The belief and the nodes (node 0 is the start), valid while the state they describe is current
  /// (during a callback policy's call; until the next step or reset of an Environment).
  const EvidenceGrid* belief = nullptr;
  const std::vector<Pose>* nodes = nullptr;
};

/// The ground truth behind a state, for labels and analysis (never a policy input at deployment).
struct StepTruth {
  /// Per node: ΔF(a | s) / F(V), the reward taking it now would give (0 for visited nodes).
  std::vector<double> marginal_coverage;
  /// Per node: the clairvoyant oracle's Q (what the action covers plus the oracle's roll-out after it,
  /// / F(V); the training labels, with train.oracle_replan); NaN for infeasible nodes. Empty unless
  /// asked for: it costs one oracle roll-out per feasible node.
  std::vector<double> oracle_q;
};

class Environment {
 public:
  /// Reads the configuration with the CLI's rules (unknown keys refused); throws InputError naming
  /// the file or field. Worlds are built when an instance of theirs is first reset.
  explicit Environment(const EnvironmentOptions& options);
  ~Environment();
  Environment(Environment&&) noexcept;
  Environment& operator=(Environment&&) noexcept;

  /// worlds × node sets, as explore eval numbers them (instance i: world i / node_sets, node set i % node_sets).
  std::size_t instance_count() const;
  int horizon() const;
  double budget() const;
  int dims() const;  ///< 2 or 3
  static std::vector<std::string> feature_names();

  /// Starts the episode on `instance`: the robot at the start node, its first scan integrated.
  /// Throws InputError for an index out of range. Cost: building the instance (its views and travel
  /// costs; the world too, on its first use).
  void reset(std::size_t instance);
  /// Takes node `action` (must be feasible; InputError otherwise) and returns its reward ΔF / F(V).
  double step(int action);
  bool terminated() const;      ///< no feasible node is left (the budget is spent or every node visited)
  bool truncated() const;       ///< T steps were taken
  double total_reward() const;  ///< sum of the rewards so far, added in step order (as explore eval does)

  std::size_t instance() const;
  /// The current instance's nodes (node 0 is the start).
  const std::vector<Pose>& nodes() const;
  const std::vector<int>& path() const;  ///< visited nodes, start first
  const GridGeometry& grid() const;
  /// The current instance's ground-truth world (for a simulator: the scans a robot there would take).
  const World& world() const;
  /// The configured sensor (sensor.*).
  const SensorConfig& sensor() const;
  /// The belief (read only). It lives as long as the episode: keep episode_handle() to hold it past
  /// the next reset.
  const EvidenceGrid& belief() const;
  std::shared_ptr<const void> episode_handle() const;

  /// Cost: the features need every feasible node's information gain on the current belief (cached
  /// between steps where no update could change it) plus O(feasible²) for the neighbourhood features.
  Observation observe(bool with_features = true) const;
  StepTruth truth(bool with_oracle_q = false) const;

  /// The choice of a registered policy (a heuristic, random, greedy, oracle, explore:MODEL, ...) at the
  /// current state, with the random stream explore eval gives that policy on this instance: rolling a
  /// policy out through policy_action and step reproduces its explore eval episode bit for bit. A
  /// policy object serves one episode; it is created at its first call after reset.
  int policy_action(const std::string& policy);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

/// A policy implemented outside the library: returns a feasible node for the observation. `truth` is
/// the state's ground truth (StepTruth::marginal_coverage; oracle_q left empty), which a clairvoyant
/// reference may read and a deployable policy must not.
using CallbackPolicy = std::function<int(const Observation& observation, const StepTruth& truth)>;

/// Registers `fn` under the policy name "callback:" + name (replacing an earlier one of that name), for
/// explore::run_evaluation and Environment::policy_action. Thread-safe; the evaluation calls it from its
/// worker threads, one episode per thread at a time. A returned node that is not feasible stops the
/// evaluation with an InputError naming the policy.
void register_callback_policy(const std::string& name, CallbackPolicy fn);
void unregister_callback_policy(const std::string& name);
/// The callback:NAME family for a hand-made PlannerConfig (PlannerConfig::policy_plugins;
/// Planner::from_config_file adds it): the functions registered above, looked up when the planner is made.
std::shared_ptr<const PolicyPlugin> callback_policies();

}  // namespace explore
