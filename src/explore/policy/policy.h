#pragma once
// Policies choose the next node. New policies register a factory in policy/registry.cpp.
#include <memory>
#include <string>
#include <utility>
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
  /// Per-decision numbers a policy reports for the episode record (name, one value per decision), e.g.
  /// the hallucinating oracle's effective sample size. Empty for most policies.
  virtual std::vector<std::pair<std::string, std::vector<double>>> diagnostics() const { return {}; }
};

struct HallucinationPool;

/// The hallucinating oracle's options (hallucinating_oracle.* in a config; docs/CONFIG.md).
struct HallucinationSettings {
  /// K: prior worlds in the pool. With 64, a decision on the 2D paper preset takes 0.16-0.30 s on 2
  /// threads (docs/PERFORMANCE.md) and the posterior still has several worlds to spread over early on.
  int pool_size = 64;
  /// ε: probability that one cell of a recorded ray disagrees with a pool world (a free cell crossed
  /// where the world has an object, or a hit where it has none). It keeps every log-weight finite; 0.05
  /// is a noisy-laser figure, and smaller values make the posterior collapse onto one world sooner.
  double epsilon = 0.05;
  /// Value only the top_k worlds by posterior weight (renormalised); 0 = every pool world.
  int top_k = 0;
  /// Threads inside one decision (the K × |A| roll-outs). 1 in evaluations, which already run one
  /// instance per thread; more for a single robot.
  int threads = 1;
};

/// Parameters shared by the built-in policies.
struct PolicySettings {
  /// λ in the heuristic score IG(v)/ΣIG − λ·d(v)/Σd (sums over the feasible nodes). λ = 0.1 (chosen by the sweep in docs/CONFIG.md) lets the gain dominate and breaks near-ties toward closer nodes; λ = 1 would weigh a
  /// candidate's share of the total gain and its share of the total travel distance equally.
  double lambda = 0.1;
  HallucinationSettings hallucination;
  /// The hallucinating oracle's prior worlds and the oracle its roll-outs use (built once per
  /// evaluation by eval/prior_pool.h; null when no policy needs it).
  std::shared_ptr<const HallucinationPool> pool;
};

/// Names of the built-in policies, in report order: the default `policies` list. The hallucinating
/// oracle is built in too but left out of it (it costs K × |A| oracle roll-outs per decision).
const std::vector<std::string>& builtin_policy_names();

/// Creates a policy by name; throws InputError for an unknown name (listing the known ones).
std::unique_ptr<Policy> make_policy(const std::string& name, const PolicySettings& settings);

/// Throws InputError (field "policies") if a name is unknown; cheap, for validating configs early.
void check_policy_name(const std::string& name);

}  // namespace explore
