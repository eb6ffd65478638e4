#pragma once
// Policies choose the next node. New policies register a factory in policy/registry.cpp.
#include <memory>
#include <string>
#include <vector>

#include "explore/core/rng.h"
#include "explore/episode/episode.h"

namespace explore {

class Policy {
 public:
  virtual ~Policy() = default;
  virtual std::string name() const = 0;
  /// Picks one action from `feasible` (non-empty, ascending). Called once per step; may keep state
  /// across the steps of one episode (a policy object serves a single episode).
  virtual int select(const Episode& episode, const std::vector<int>& feasible, Rng& rng) = 0;
};

/// Parameters shared by the built-in policies.
struct PolicySettings {
  /// λ in the heuristic score IG(v)/ΣIG − λ·d(v)/Σd (sums over the feasible nodes). λ = 0.1 (chosen by the sweep in docs/CONFIG.md) lets the gain dominate and breaks near-ties toward closer nodes; λ = 1 would weigh a
  /// candidate's share of the total gain and its share of the total travel distance equally.
  double lambda = 0.1;
};

/// Names of the built-in policies, in report order.
const std::vector<std::string>& builtin_policy_names();

/// Creates a policy by name; throws InputError for an unknown name (listing the known ones).
std::unique_ptr<Policy> make_policy(const std::string& name, const PolicySettings& settings);

/// Throws InputError (field "policies") if a name is unknown; cheap, for validating configs early.
void check_policy_name(const std::string& name);

}  // namespace explore
