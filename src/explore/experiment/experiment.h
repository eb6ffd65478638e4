#pragma once
// The experiment configuration shared by `explore eval` (and later `explore train`): every parameter
// with its documented default (docs/CONFIG.md). Loading validates everything up front.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "explore/core/splits.h"
#include "explore/episode/episode.h"
#include "explore/experiment/config_tree.h"
#include "explore/experiment/world_source.h"
#include "explore/learn/trainer.h"
#include "explore/policy/policy.h"
#include "explore/sensor/sensor.h"
#include "explore/views.h"

namespace explore {

/// Where the hallucinating oracle's prior worlds come from (hallucinating_oracle.prior).
struct PriorSource {
  /// The prior's generator: the evaluation's own (a generated-world evaluation whose config is also the
  /// training config), or world.generator of the config file named by hallucinating_oracle.prior (the
  /// training config of a model evaluated on imported maps). Its grid is replaced by each evaluated
  /// world's grid, so that pool worlds lie in the robot's frame.
  GeneratorMixture generator;
  std::string file;        ///< hallucinating_oracle.prior, or empty (the evaluation's generator)
  bool available = false;  ///< false: file worlds and no prior file (the policy is then refused)
};

struct ExperimentConfig {
  std::uint64_t seed = 1;  ///< master seed; every random choice derives from it
  /// The stream the evaluated worlds and node sets come from (core/splits.h): dev unless the run is
  /// `explore eval --split test`.
  Stream split = Stream::Dev;
  PriorSource prior;
  EpisodeConfig episode;  ///< budget, horizon, belief
  int nodes = 300;        ///< |A|: nodes per node set, start included
  /// travel.cost: how far apart nodes are for the budget, feasibility, the oracle and the features
  /// (world/geodesic.h). Euclidean by default, the paper's setting.
  TravelCost travel = TravelCost::Euclidean;
  std::optional<Pose> start;  ///< [x, y, heading_deg] (2D) or [x, y, z, heading_deg, pitch_deg] (3D)
  SensorConfig sensor;        ///< laser in 2D worlds, depth camera in 3D worlds
  ViewSamplingConfig views;   ///< 3D node sampling (views.*)
  PolicySettings policy;      ///< lambda
  std::vector<std::string> policies;
  /// The registry `policies` and planner.policy were checked against (read_experiment's): the one that
  /// evaluations, replays, the environment and the planner make them from.
  std::shared_ptr<const PolicyRegistry> policy_registry;
  WorldSource world;   ///< world.generator (default), or world.maps, world.scenes, world.tum
  int worlds = 10;     ///< eval.worlds: generated worlds (generator source only)
  int node_sets = 10;  ///< eval.node_sets: random node sets per world
  std::vector<int> snapshot_steps = {7, 15, 30};
  int snapshot_instance = 0;  ///< which instance's episodes are drawn
  int threads = 0;            ///< 0 = all cores
  /// planner.policy: what explore::Planner::from_config_file runs; empty = the first of `policies`.
  std::string planner_policy;

  int world_count() const { return world.from_files() ? static_cast<int>(world.files.size()) : worlds; }
  int instance_count() const { return world_count() * node_sets; }
};

/// Marks as read the parameters of every generator the configuration does not use. The builds before
/// the generator registry recorded all of a run's dimension in results.json and config.json; they had
/// no effect, so replay and train --resume of such runs accept them.
void accept_legacy_generator_keys(ConfigTree& tree, const ExperimentConfig& config);

/// The split is chosen on the command line only (explore eval --split), so that a test number is never
/// made by a config file or an override by accident: throws InputError when `tree` has a `split` key.
/// `command` ("explore eval", "explore train") completes the message.
void refuse_split_key(const ConfigTree& tree, const std::string& command);

/// Reads and validates the train.* section (docs/CONFIG.md, "Training"); InputError names the key.
TrainConfig read_train_config(ConfigTree& tree);

/// Reads PREFIX.exponents and PREFIX.local_search (docs/CONFIG.md, "Oracle") into `oracle`, leaving
/// its `replan` as it is; InputError names the key. "oracle" is the evaluated oracle, "train.oracle"
/// the labels' planner (which defaults to the former).
void read_oracle_planner(ConfigTree& tree, OracleConfig& oracle, const std::string& prefix = "oracle");

/// Reads and validates an experiment from a config tree (overrides already applied) and records the
/// resolved values in the tree; policy names are checked against `registry` (usually
/// standard_policies()), which the config keeps. The caller reads any other sections, then calls
/// check_unknown_keys().
ExperimentConfig read_experiment(ConfigTree& tree, std::shared_ptr<const PolicyRegistry> registry);

}  // namespace explore
