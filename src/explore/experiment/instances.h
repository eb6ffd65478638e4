#pragma once
// Worlds and instances of an experiment, built one way for every stage: `explore eval`, `explore train`
// (training and validation instances), replay, the online planner's grid and the hallucinating
// oracle's prior. Every world and node set comes from the configuration's seed and a stream
// (core/splits.h).
#include <cstddef>
#include <memory>
#include <vector>

#include "explore/episode/instance.h"
#include "explore/experiment/experiment.h"
#include "explore/learn/trainer.h"
#include "explore/grid.h"

namespace explore {

/// The seed generated world w of the configuration's split is drawn from.
std::uint64_t world_seed(const ExperimentConfig& config, std::size_t w);

/// Builds world `index` of an experiment (generated from the seed and the index, or loaded from the
/// index-th map file).
World build_world(const ExperimentConfig& config, std::size_t index);

/// Builds all the worlds of an experiment, in parallel.
std::vector<std::shared_ptr<const World>> build_worlds(const ExperimentConfig& config);

/// Instance (world w, node set k) of an experiment, on world w already built: the node set drawn from
/// the seed, the views computed. What evaluate() runs and explore replay rebuilds.
ProblemInstance build_eval_instance(const ExperimentConfig& config, std::shared_ptr<const World> world, std::size_t w,
                                    std::size_t k);

/// The training context: train.worlds × train.node_sets instances of the train stream and
/// train.validation_worlds × train.validation_node_sets of the validation stream (core/splits.h: disjoint
/// from the dev stream that explore eval uses), built in parallel, with the
/// memory they will need checked first. Throws InputError for imported worlds (training needs a
/// generator).
TrainContext make_train_context(const ExperimentConfig& experiment, const TrainConfig& train);

}  // namespace explore
