#pragma once
// The policies a run of explore can name: the registry that the assembly layers (the CLI, the library
// API) build and hand down through ExperimentConfig::policy_registry. Each call builds a new one, so
// nothing is registered behind a caller's back.
#include <memory>

#include "explore/policy/policy.h"

namespace explore {

/// The built-in policies (policy/registry.cpp) and the learned ones, explore:MODEL_FILE
/// (learn/learned_policy.h). The API adds callback:NAME to a copy (api/environment.cpp).
std::shared_ptr<const PolicyRegistry> standard_policies();

}  // namespace explore
