#pragma once
// The policies the library API can name (not installed): what run_evaluation, Environment, Planner and
// the other entry points hand down as the configuration's registry.
#include <memory>

#include "explore/policy/policy.h"

namespace explore {

/// standard_policies() and callback:NAME, the functions register_callback_policy holds (looked up when a
/// name is checked or a policy made, so a callback registered later is found). Defined in
/// api/environment.cpp beside the callbacks.
std::shared_ptr<const PolicyRegistry> api_policies();

}  // namespace explore
