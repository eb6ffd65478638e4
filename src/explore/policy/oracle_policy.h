#pragma once
// The clairvoyant oracle as a policy (it reads the true coverage, so it is a reference, not a robot).
#include "explore/oracle/gcb.h"
#include "explore/policy/policy.h"

namespace explore {

/// `oracle` re-plans with GCB after every step and takes the first node of the plan;
/// `oracle_open_loop` plans once and follows the plan, re-planning only when it is used up. With
/// nothing left to gain within the budget, both move to the nearest feasible node.
class OraclePolicy : public Policy {
 public:
  explicit OraclePolicy(bool replan) : replan_(replan) {}
  std::string name() const override { return replan_ ? "oracle" : "oracle_open_loop"; }
  int select(const Episode& episode, const std::vector<int>& feasible, Rng& rng) override;

 private:
  bool replan_;
  std::vector<int> plan_;
};

}  // namespace explore
