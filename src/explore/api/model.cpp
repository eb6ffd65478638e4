// explore::Model (include/explore/model.h): the public face of learn/q_model.h.
#include "explore/model.h"

#include <algorithm>

#include "explore/learn/features.h"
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

}  // namespace explore
