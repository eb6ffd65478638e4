#pragma once
// π̂(s, ψ) = argmax over feasible actions of Q̂(features(s, ψ, a)), and the `explore:MODEL` policy
// family that makes it available by name (policy/policy.h, PolicyRegistry::add_family).
#include <memory>

#include "explore/learn/q_model.h"
#include "explore/policy/policy.h"

namespace explore {

class LearnedPolicy : public Policy {
 public:
  LearnedPolicy(std::shared_ptr<const QModel> model, std::string name)
      : model_(std::move(model)), name_(std::move(name)) {}
  std::string name() const override { return name_; }
  /// Ties go to the lowest node index.
  int select(const Episode& episode, const std::vector<int>& feasible, Rng& rng) override;
  /// kind "learned" and the model's own description (QModel::about: its algorithm and how its labels
  /// were made; "unrecorded" for a model file older than format version 5).
  std::string about() const override;

 private:
  std::shared_ptr<const QModel> model_;
  std::string name_;
};

/// The `explore:MODEL_FILE` family. A name's check loads the model (QModel::load_shared), so an unusable
/// file is refused early.
PolicyFamily learned_policy_family();
/// Adds learned_policy_family() to `registry` (experiment/standard_policies.h does, for every run).
void add_learned_policies(PolicyRegistry& registry);

}  // namespace explore
