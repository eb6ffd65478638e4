#pragma once
// π̂(s, ψ) = argmax over feasible actions of Q̂(features(s, ψ, a)).
#include <memory>

#include "explore/learn/q_model.h"
#include "explore/policy/policy.h"

namespace explore {

class LearnedPolicy : public Policy {
 public:
  LearnedPolicy(std::shared_ptr<const QModel> model, std::string name) : model_(std::move(model)), name_(std::move(name)) {}
  std::string name() const override { return name_; }
  /// Ties go to the lowest node index.
  int select(const Episode& episode, const std::vector<int>& feasible, Rng& rng) override;

 private:
  std::shared_ptr<const QModel> model_;
  std::string name_;
};

}  // namespace explore
