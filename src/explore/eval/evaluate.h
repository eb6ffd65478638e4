#pragma once
// Evaluation of a set of policies on a test set of (world, node set) instances.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "explore/core/stats.h"
#include "explore/episode/episode.h"
#include "explore/episode/instance.h"
#include "explore/eval/eval_checkpoint.h"
#include "explore/experiment/experiment.h"
#include "explore/experiment/instances.h"
#include "explore/grid.h"

namespace explore {

struct PolicyEvaluation {
  std::string name;
  std::string about = "{}";                   ///< what the policy is (Policy::about, JSON text)
  std::vector<std::vector<double>> episodes;  ///< per instance: cumulative reward after steps 1..T
  std::vector<std::vector<double>> steps;     ///< per instance: reward of each step 1..T
  std::vector<std::vector<double>> costs;     ///< per instance: path length after steps 1..T
  std::vector<std::vector<int>> paths;        ///< per instance: visited nodes, start first
  /// per instance: the routes driven (EpisodeResult::routes; travel.known: belief, else empty)
  std::vector<std::vector<std::vector<Pose>>> routes;
  std::vector<std::uint64_t> seeds;    ///< per instance: the episode's seed (episode_seed)
  std::vector<MeanCI> per_step;        ///< mean and 95% CI of cumulative reward after each step
  MeanCI final;                        ///< per_step.back()
  std::vector<double> final_cost;      ///< per instance: path length used
  std::vector<std::uint8_t> stranded;  ///< per instance: 1 if the robot was stranded (EpisodeResult::stranded)
  std::vector<Snapshot> snapshots;     ///< of the snapshot instance
  /// per instance: the policy's per-decision numbers (EpisodeResult::diagnostics)
  std::vector<std::vector<std::pair<std::string, std::vector<double>>>> diagnostics;
};

/// What identifies instance i, for episodes.jsonl and explore replay.
struct InstanceRecord {
  std::size_t world = 0, node_set = 0;  ///< instance i = world · node_sets + node_set
  std::string label;
  std::vector<Pose> nodes;
  std::size_t coverable = 0;  ///< F(V) in object cells
  std::size_t objects = 0;    ///< object cells of the world
};

struct Evaluation {
  std::vector<PolicyEvaluation> policies;  ///< in config order
  std::vector<InstanceRecord> instances;
  std::shared_ptr<const ProblemInstance> snapshot_instance;  ///< the instance the snapshots show
  MeanCI coverable_fraction;                                 ///< F(V) / all object cells, over instances
  double wall_seconds = 0.0;
  int threads = 1;
};

/// The seed of policy `policy`'s episode on instance i of the configuration's split.
std::uint64_t episode_seed(const ExperimentConfig& config, std::size_t instance, const std::string& policy);

/// The instance list is worlds × node sets (instance i = world i / node_sets, node set i % node_sets).
/// Instances run in parallel on config.threads threads; every random choice derives from config.seed
/// and the instance index, so results do not depend on the thread count. `progress(done, total)` is
/// called after each instance. With an active `checkpoint`, each finished instance is kept there and
/// the instances it already holds are read instead of run (the same results, bit for bit).
Evaluation evaluate(const ExperimentConfig& config, const std::function<void(std::size_t, std::size_t)>& progress = {},
                    const EvalCheckpoint& checkpoint = {});

}  // namespace explore
