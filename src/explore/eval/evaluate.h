#pragma once
// Evaluation of a set of policies on a test set of (world, node set) instances.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "explore/config/experiment.h"
#include "explore/core/stats.h"
#include "explore/episode/episode.h"
#include "explore/episode/instance.h"
#include "explore/world/grid.h"

namespace explore {

struct PolicyEvaluation {
  std::string name;
  std::vector<std::vector<double>> episodes;  ///< per instance: cumulative reward after steps 1..T
  std::vector<MeanCI> per_step;               ///< mean and 95% CI of cumulative reward after each step
  MeanCI final;                               ///< per_step.back()
  std::vector<double> final_cost;             ///< per instance: path length used
  std::vector<Snapshot> snapshots;            ///< of the snapshot instance
};

struct Evaluation {
  std::vector<PolicyEvaluation> policies;  ///< in config order
  std::shared_ptr<const ProblemInstance> snapshot_instance;  ///< the instance the snapshots show
  MeanCI coverable_fraction;  ///< F(V) / all object cells, over instances
  double wall_seconds = 0.0;
  int threads = 1;
};

/// Builds world `index` of an experiment (generated from the seed and the index, or loaded from the
/// index-th map file).
World build_world(const ExperimentConfig& config, std::size_t index);

/// Builds all the worlds of an experiment, in parallel.
std::vector<std::shared_ptr<const World>> build_worlds(const ExperimentConfig& config);

/// The instance list is worlds × node sets (instance i = world i / node_sets, node set i % node_sets).
/// Instances run in parallel on config.threads threads; every random choice derives from config.seed
/// and the instance index, so results do not depend on the thread count. `progress(done, total)` is
/// called after each instance.
Evaluation evaluate(const ExperimentConfig& config,
                    const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace explore
