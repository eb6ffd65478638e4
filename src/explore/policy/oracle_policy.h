#pragma once
// The clairvoyant oracle as a policy (it reads the true coverage, so it is a reference, not a robot).
#include "explore/oracle/oracle.h"
#include "explore/policy/policy.h"

namespace explore {

/// `oracle` re-plans (plan_oracle: the family of GCB plans and local search, per `planner`) after every
/// step and takes the first node of the plan;
/// `oracle_open_loop` plans once and follows the plan, re-planning only when it is used up. With
/// nothing left to gain within the budget, both move to the nearest feasible node.
class OraclePolicy : public Policy {
 public:
  /// `planner.replan` is not read: `replan` says it.
  OraclePolicy(bool replan, OracleConfig planner = {}) : replan_(replan), planner_(std::move(planner)) {}
  std::string name() const override { return replan_ ? "oracle" : "oracle_open_loop"; }
  int select(const Episode& episode, const std::vector<int>& feasible, Rng& rng) override;
  std::string about() const override;

 private:
  bool replan_;
  OracleConfig planner_;
  std::vector<int> plan_;
};

/// `oracle_argmax_q`: argmax over feasible a of the clairvoyant Q^{π_OR}(s, φ, a) (reward of a plus the
/// oracle's roll-out from s ∪ a in the true world; ties to the lowest index). It is the
/// hallucinating oracle with a perfect posterior, so the two together separate what the posterior
/// costs from what one-step Q-argmax planning costs. |A_feas| roll-outs per decision.
class OracleArgmaxQPolicy : public Policy {
 public:
  explicit OracleArgmaxQPolicy(OracleConfig oracle) : oracle_(oracle) {}
  std::string name() const override { return "oracle_argmax_q"; }
  int select(const Episode& episode, const std::vector<int>& feasible, Rng& rng) override;
  std::string about() const override;

 private:
  OracleConfig oracle_;
};

}  // namespace explore
