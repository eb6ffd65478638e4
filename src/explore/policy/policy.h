#pragma once
// The policies by name (PolicyRegistry). The Policy interface itself lives beside the episode runner
// (episode/policy.h); a new built-in policy is its class plus one line in policy/registry.cpp.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "explore/core/rng.h"
#include "explore/episode/episode.h"
#include "explore/episode/policy.h"
#include "explore/oracle/oracle.h"
#include "explore/policy_plugin.h"

namespace explore {

struct HallucinationPool;

/// How the hallucinating oracle turns its prior worlds into posterior samples
/// (hallucinating_oracle.posterior).
enum class Posterior {
  /// Each prior world as drawn, weighted by the likelihood of every recorded ray (self-normalised
  /// importance sampling; the weights collapse onto the least-wrong world within a few scans).
  Reweight,
  /// Each prior world with every cell the robot has observed replaced by what it observed (free, or
  /// occupied), the rest as drawn: K samples that all agree with the history, equally weighted.
  Composite,
};
const char* posterior_name(Posterior posterior);
/// Sets `out` from "reweight" or "composite"; false for any other name.
bool parse_posterior(const std::string& name, Posterior& out);

/// The hallucinating oracle's options (hallucinating_oracle.* in a config; docs/CONFIG.md).
struct HallucinationSettings {
  /// hallucinating_oracle.posterior: composite, chosen on the dev split of the four 2D paper presets
  /// (docs/reproduction/hallucination.md: above reweight on parallel_lines, level on the other three).
  Posterior posterior = Posterior::Composite;
  /// K: prior worlds in the pool. With 64 the posterior still has several worlds to spread over early on;
  /// a decision's cost grows with K (docs/PERFORMANCE.md, "The hallucinating oracle").
  int pool_size = 64;
  /// ε (reweight only): probability that one cell of a recorded ray disagrees with a pool world (a free cell crossed
  /// where the world has an object, or a hit where it has none). It keeps every log-weight finite; 0.05
  /// is a noisy-laser figure, and smaller values make the posterior collapse onto one world sooner.
  double epsilon = 0.05;
  /// Reweight only: hallucinating_oracle.likelihood. false ("per_ray"): every cell of every recorded
  /// ray counts, so a cell crossed by several rays counts once per ray; true ("unique_cells"): each
  /// cell a view measured counts once (hit wins over free, as in the belief update).
  bool unique_cells = false;
  /// Reweight only: hallucinating_oracle.temperature τ: each view's log-likelihood is divided by τ
  /// before it is added, so τ > 1 softens the collapse onto one world (1 = the plain likelihood).
  double temperature = 1.0;
  /// Value only the top_k worlds by posterior weight (renormalised; with equal weights, the first
  /// top_k); 0 = every pool world.
  int top_k = 0;
  /// Threads inside one decision (the K × |A| roll-outs). 1 in evaluations, which already run one
  /// instance per thread; more for a single robot.
  int threads = 1;
};

/// frontier.* in a config (docs/CONFIG.md). The defaults are explore_lite's launch file's.
struct FrontierSettings {
  double potential_scale = 3.0;  ///< weight of the distance to a frontier in frontier_cost
  double gain_scale = 1.0;       ///< weight of a frontier's size in frontier_cost
  double min_size = 0.75;        ///< metres: a frontier counts once its cells × resolution reach this
  /// frontier_cost's goal on the cheapest frontier: its centroid (explore_lite as released) or its cell
  /// closest to the robot (explore_lite's Frontier::middle, which some of its forks drive to). A ring of
  /// frontier around a robot in the open has its centroid at the robot, so `closest` keeps it moving.
  bool goal_closest = false;
};

/// Parameters shared by the built-in policies.
struct PolicySettings {
  /// λ in the heuristic score IG(v)/ΣIG − λ·d(v)/Σd (sums over the feasible nodes). λ = 0.1 (chosen by the sweep in
  /// docs/CONFIG.md) lets the gain dominate and breaks near-ties toward closer nodes; λ = 1 would weigh a candidate's
  /// share of the total gain and its share of the total travel distance equally.
  double lambda = 0.1;
  /// `lambdas`: a heuristic's own λ by policy name, chosen per preset on dev (studies/tune-lambda.yaml,
  /// docs/baselines/); a heuristic without an entry uses `lambda`.
  std::map<std::string, double> heuristic_lambda;
  double lambda_for(const std::string& heuristic) const {
    const auto it = heuristic_lambda.find(heuristic);
    return it == heuristic_lambda.end() ? lambda : it->second;
  }
  HallucinationSettings hallucination;
  FrontierSettings frontier;
  /// The clairvoyant planner (oracle.exponents, oracle.local_search) of the oracle policies and of
  /// every oracle roll-out; `replan` is train.oracle_replan, the roll-out behind Q^{π_OR} for
  /// oracle_argmax_q (the labels' oracle). The `oracle` and `oracle_open_loop` policies re-plan or not
  /// by their name.
  OracleConfig oracle = open_loop_oracle();
  /// The hallucinating oracle's prior worlds and the oracle its roll-outs use (built once per
  /// evaluation by eval/prior_pool.h; null when no policy needs it).
  std::shared_ptr<const HallucinationPool> pool;
};

/// A family of policies named PREFIX + argument, e.g. "explore:" + a model file, added by a layer above
/// this one (learn/learned_policy.h) so that the registry needs nothing from it. `make(argument, full
/// name, settings)` builds one; `check(argument)` throws InputError when the argument is unusable. The
/// unknown-name message lists it as prefix + argument + " for " + description ("explore:MODEL_FILE for a
/// learned policy"); `kind` is its policies' kind.
struct PolicyFamily {
  std::string prefix, argument, kind, description;
  std::function<std::unique_ptr<Policy>(const std::string&, const std::string&, const PolicySettings&)> make;
  std::function<void(const std::string&)> check;
};

/// A family as the public API hands it around (explore/policy_plugin.h, PlannerConfig::policy_plugins):
/// made by the layer that owns the family (learned_policies(), callback_policies()).
struct PolicyPlugin {
  PolicyFamily family;
};

/// A registered policy: its name (for a family, prefix + argument, e.g. "explore:MODEL_FILE"), its kind
/// (heuristic, baseline, clairvoyant, yardstick, learned, callback: the `kind` of its about()), what it
/// is in one line, and whether it is in the default `policies` list.
struct PolicyInfo {
  std::string name, kind, description;
  bool in_default_list = false;
};

/// The policies a run can name: the built-in ones (policy/registry.cpp: one heuristic per registered
/// metric, then the baselines, the clairvoyant policies and the hallucinating oracle) and the families
/// added to this registry. A plain value with no global state: the assembly layer builds one
/// (experiment/standard_policies.h: the built-ins and explore:MODEL; the API adds callback:NAME) and
/// hands it down to what reads policy names.
class PolicyRegistry {
 public:
  /// The built-in policies, no family.
  PolicyRegistry() = default;
  /// Adds a family; std::logic_error if one with the same prefix is there already.
  void add_family(PolicyFamily family);
  /// Names of the built-in policies in report order that the default `policies` list holds: the
  /// hallucinating oracle and oracle_argmax_q are built in too but left out (they cost K × |A| and |A|
  /// oracle roll-outs per decision), as are families.
  static const std::vector<std::string>& default_names();
  /// Every policy in registry order, then the families in the order they were added: the one list that
  /// `explore policies`, the scripts and the report read.
  std::vector<PolicyInfo> policies() const;
  /// Throws InputError (field "policies") if a name is unknown, listing the known ones; cheap, for
  /// validating configs early.
  void check(const std::string& name) const;
  /// Creates a policy by name; throws InputError as check() does.
  std::unique_ptr<Policy> make(const std::string& name, const PolicySettings& settings) const;

 private:
  const PolicyFamily* family_of(const std::string& name) const;
  std::vector<PolicyFamily> families_;
};

}  // namespace explore
