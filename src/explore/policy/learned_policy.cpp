#include "explore/policy/learned_policy.h"

#include "explore/learn/features.h"

namespace explore {

int LearnedPolicy::select(const Episode& ep, const std::vector<int>& feasible, Rng&) {
  const std::vector<FeatureVector> features = compute_features(ep, feasible);
  std::size_t best = 0;
  double best_q = -1e300;
  for (std::size_t i = 0; i < feasible.size(); ++i) {
    const double q = model_->predict(features[i]);
    if (q > best_q) best_q = q, best = i;
  }
  return feasible[best];
}

}  // namespace explore
