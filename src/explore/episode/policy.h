#pragma once
// The interface every policy implements: choose the next node of an episode. It lives beside the
// episode runner that calls it (episode/episode.h); the policies themselves are one layer up (policy/).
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
  /// What the policy is, as a JSON object's text, for results.json and every table: at least `kind`
  /// (heuristic, baseline, clairvoyant, yardstick or learned) and the settings that make it this
  /// policy (a heuristic's λ, the oracle's planner, a learned model's training: QModel::about).
  virtual std::string about() const { return R"({"kind": "unknown"})"; }
  /// The scores behind the last select(), one per feasible node in the same order (the chosen node
  /// scores highest, ties to the lowest index), or empty for a policy that does not score nodes one by
  /// one (random, the oracles' routes). What the online planner reports per candidate.
  const std::vector<double>& last_scores() const { return last_scores_; }

 protected:
  std::vector<double> last_scores_;
};

}  // namespace explore
