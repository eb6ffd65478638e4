// explore::Model and learned_policies() (include/explore/model.h): the public face of learn/q_model.h
// and learn/learned_policy.h, in the learn component.
#include "explore/model.h"

#include <algorithm>

#include "explore/learn/features.h"
#include "explore/learn/learned_policy.h"
#include "explore/learn/q_model.h"

namespace explore {

Model Model::load(const std::string& path) { return Model(std::make_shared<const QModel>(QModel::load(path))); }
std::string Model::kind() const { return model_->kind(); }
std::size_t Model::feature_count() const { return kFeatureCount; }
std::vector<std::string> Model::features_seen() const { return model_->features().names(); }

std::vector<double> Model::predict(const float* rows, std::size_t n) const {
  std::vector<FeatureVector> x(n);
  for (std::size_t i = 0; i < n; ++i) std::copy(rows + i * kFeatureCount, rows + (i + 1) * kFeatureCount, x[i].begin());
  return model_->predict(x);
}

std::shared_ptr<const PolicyPlugin> learned_policies() {
  return std::make_shared<const PolicyPlugin>(PolicyPlugin{learned_policy_family()});
}

}  // namespace explore
