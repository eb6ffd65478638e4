#include "explore/learn/q_model.h"

#include <dlib/random_forest.h>

#include <map>
#include <mutex>
#include <sstream>

#include "explore/core/checked_file.h"
#include "explore/core/error.h"

namespace explore {

using Forest = dlib::random_forest_regression_function<dlib::dense_feature_extractor>;
using Sample = dlib::dense_feature_extractor::sample_type;

struct QModel::Impl {
  Forest forest;
};

QModel::QModel() : impl_(std::make_unique<Impl>()) {}
QModel::~QModel() = default;
QModel::QModel(QModel&&) noexcept = default;
QModel& QModel::operator=(QModel&&) noexcept = default;

void validate(const ForestConfig& c, const std::string& prefix) {
  if (c.trees < 1 || c.trees > 10000) throw InputError(prefix + "trees: must be in [1, 10000]");
  if (c.min_samples_per_leaf < 1) throw InputError(prefix + "min_samples_per_leaf: must be at least 1");
  if (!(c.feature_fraction > 0 && c.feature_fraction <= 1)) throw InputError(prefix + "feature_fraction: must be in (0, 1]");
}

namespace {
Sample to_sample(const FeatureVector& f) {
  Sample s(kFeatureCount);
  for (int i = 0; i < kFeatureCount; ++i) s(i) = f[i];
  return s;
}
}  // namespace

QModel QModel::train(const std::vector<FeatureVector>& x, const std::vector<float>& y, const ForestConfig& config,
                     std::uint64_t seed) {
  if (x.empty() || x.size() != y.size()) throw std::logic_error("QModel::train: empty or mismatched data");
  dlib::random_forest_regression_trainer<dlib::dense_feature_extractor> trainer;
  trainer.set_num_trees(static_cast<std::size_t>(config.trees));
  trainer.set_min_samples_per_leaf(static_cast<std::size_t>(config.min_samples_per_leaf));
  trainer.set_feature_subsampling_fraction(config.feature_fraction);
  trainer.set_seed(std::to_string(seed));
  std::vector<Sample> xs;
  xs.reserve(x.size());
  for (const auto& f : x) xs.push_back(to_sample(f));
  std::vector<double> ys(y.begin(), y.end());
  QModel m;
  m.impl_->forest = trainer.train(xs, ys);
  return m;
}

double QModel::predict(const FeatureVector& f) const { return impl_->forest(to_sample(f)); }

void QModel::save(const std::string& path) const {
  std::ostringstream out;
  dlib::serialize(static_cast<std::uint32_t>(kFeatureCount), out);
  serialize(impl_->forest, out);  // hidden friend: found by ADL only
  write_checked_file(path, "model", kFormatVersion, out.str());
}

QModel QModel::load(const std::string& path) {
  const std::string payload = read_checked_file(path, "model", kFormatVersion);
  std::istringstream in(payload);
  QModel m;
  try {
    std::uint32_t features = 0;
    dlib::deserialize(features, in);
    if (features != kFeatureCount)
      throw InputError(path + ": model expects " + std::to_string(features) + " features, this build computes " +
                       std::to_string(kFeatureCount));
    deserialize(m.impl_->forest, in);
  } catch (const dlib::serialization_error& e) {
    throw InputError(path + ": malformed model payload (" + std::string(e.what()).substr(0, 80) + ")");
  }
  if (m.impl_->forest.get_num_trees() == 0) throw InputError(path + ": model has no trees");
  return m;
}

std::shared_ptr<const QModel> QModel::load_shared(const std::string& path) {
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const QModel>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto& slot = cache[path];
  if (!slot) slot = std::make_shared<const QModel>(load(path));
  return slot;
}

}  // namespace explore
