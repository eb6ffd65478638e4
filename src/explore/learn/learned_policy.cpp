#include "explore/learn/learned_policy.h"

#include <nlohmann/json.hpp>

#include "explore/error.h"
#include "explore/learn/features.h"

namespace explore {

std::string LearnedPolicy::about() const {
  nlohmann::json j = nlohmann::json::parse(model_->about(), nullptr, false);
  if (!j.is_object()) j = nlohmann::json::object();
  if (!j.contains("algorithm")) j["algorithm"] = "unrecorded (a model file older than format version 5)";
  j["kind"] = "learned";
  return j.dump();
}

int LearnedPolicy::select(const Episode& ep, const std::vector<int>& feasible, Rng&) {
  const std::vector<FeatureVector> features = compute_features(ep, feasible, model_->features());
  last_scores_ = model_->predict(features);
  std::size_t best = 0;
  for (std::size_t i = 1; i < feasible.size(); ++i)
    if (last_scores_[i] > last_scores_[best]) best = i;
  return feasible[best];
}

PolicyFamily learned_policy_family() {
  return {"explore:",
          "MODEL_FILE",
          "learned",
          "a learned policy",
          [](const std::string& model, const std::string& name, const PolicySettings&) -> std::unique_ptr<Policy> {
            return std::make_unique<LearnedPolicy>(QModel::load_shared(model), name);
          },
          [](const std::string& model) {
            if (model.empty()) throw InputError("policies: 'explore:' must be followed by a model file path");
            QModel::load_shared(model);  // throws InputError if unusable
          }};
}

void add_learned_policies(PolicyRegistry& registry) { registry.add_family(learned_policy_family()); }

}  // namespace explore
