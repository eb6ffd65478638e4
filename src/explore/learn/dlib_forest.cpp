// dlib's random_forest_regression_trainer: Breiman's random forest with per-tree seeds, so training is
// deterministic whatever the size of dlib's thread pool.
#include <dlib/random_forest.h>

#include <sstream>

#include "explore/core/error.h"
#include "explore/learn/regressor.h"

namespace explore {
namespace {

using Forest = dlib::random_forest_regression_function<dlib::dense_feature_extractor>;
using Sample = dlib::dense_feature_extractor::sample_type;

Sample to_sample(const FeatureVector& f) {
  Sample s(kFeatureCount);
  for (int i = 0; i < kFeatureCount; ++i) s(i) = f[i];
  return s;
}

// dlib's serialize for forests is a hidden friend, found by argument-dependent lookup only, and a
// member named serialize would hide it; hence this free function.
void write_forest(const Forest& forest, std::ostream& out) { serialize(forest, out); }

class DlibForest : public Regressor {
 public:
  explicit DlibForest(Forest forest) : forest_(std::move(forest)) {}
  void predict(const FeatureVector* rows, std::size_t n, double* out) const override {
    Sample s(kFeatureCount);
    for (std::size_t r = 0; r < n; ++r) {
      for (int i = 0; i < kFeatureCount; ++i) s(i) = rows[r][i];
      out[r] = forest_(s);
    }
  }
  std::string serialize() const override {
    std::ostringstream out;
    write_forest(forest_, out);
    return out.str();
  }

 private:
  Forest forest_;
};

}  // namespace

std::unique_ptr<Regressor> train_dlib_forest(const std::vector<FeatureVector>& x, const std::vector<float>& y,
                                             const ForestConfig& config, std::uint64_t seed) {
  dlib::random_forest_regression_trainer<dlib::dense_feature_extractor> trainer;
  trainer.set_num_trees(static_cast<std::size_t>(config.trees));
  trainer.set_min_samples_per_leaf(static_cast<std::size_t>(config.min_samples_per_leaf));
  trainer.set_feature_subsampling_fraction(config.feature_fraction);
  trainer.set_seed(std::to_string(seed));
  std::vector<Sample> xs;
  xs.reserve(x.size());
  for (const auto& f : x) xs.push_back(to_sample(f));
  const std::vector<double> ys(y.begin(), y.end());
  return std::make_unique<DlibForest>(trainer.train(xs, ys));
}

std::unique_ptr<Regressor> load_dlib_forest(const std::string& bytes, const std::string& origin) {
  std::istringstream in(bytes);
  Forest forest;
  try {
    deserialize(forest, in);
  } catch (const dlib::serialization_error& e) {
    throw InputError(origin + ": malformed random-forest payload (" + std::string(e.what()).substr(0, 80) + ")");
  }
  if (forest.get_num_trees() == 0) throw InputError(origin + ": model has no trees");
  return std::make_unique<DlibForest>(std::move(forest));
}

}  // namespace explore
