#include "explore/policy/learned_policy.h"

#include "explore/learn/features.h"

namespace explore {

int LearnedPolicy::select(const Episode& ep, const std::vector<int>& feasible, Rng&) {
  const std::vector<FeatureVector> features = compute_features(ep, feasible);
  const std::vector<double> q = model_->predict(features);
  std::size_t best = 0;
  for (std::size_t i = 1; i < feasible.size(); ++i)
    if (q[i] > q[best]) best = i;
  return feasible[best];
}

}  // namespace explore
