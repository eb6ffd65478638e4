#pragma once
// The hallucinating oracle's prior pool for an evaluation: K worlds per distinct grid of the evaluated
// worlds, drawn from the prior's generator with seeds of the `prior` stream (core/splits.h).
#include <memory>
#include <vector>

#include "explore/experiment/experiment.h"
#include "explore/policy/hallucinating_oracle.h"

namespace explore {

/// Whether the configuration's policies include the hallucinating oracle.
bool needs_prior_pool(const ExperimentConfig& config);

/// Pool world k of a grid: the prior generator at that grid's size and resolution, from
/// stream_world_seed(seed, prior, k), placed at the grid's origin. Every evaluated world of the same
/// grid shares the same K worlds.
World build_prior_world(const ExperimentConfig& config, const GridGeometry& geometry, std::size_t k);

/// The pool for `worlds` (K = hallucinating_oracle.pool_size worlds per distinct grid), built on
/// config.threads threads; the same worlds on any thread count.
std::shared_ptr<const HallucinationPool> build_prior_pool(const ExperimentConfig& config,
                                                          const std::vector<std::shared_ptr<const World>>& worlds);

/// config.policy with the prior pool attached when a policy needs it (else unchanged).
PolicySettings policy_settings_for(const ExperimentConfig& config,
                                   const std::vector<std::shared_ptr<const World>>& worlds);

}  // namespace explore
