// The regressor registry: a new kind is one file implementing Regressor (with its train and load
// functions) plus one line in the table below.
#include "explore/core/error.h"
#include "explore/learn/regressor.h"

namespace explore {
namespace {

std::unique_ptr<Regressor> train_forest_kind(const std::vector<FeatureVector>& x, const std::vector<float>& y,
                                             const StateGroups&, const RegressorConfig& config, std::uint64_t seed,
                                             int) {
  return train_dlib_forest(x, y, config.forest, seed);  // dlib's forest uses its own thread pool
}

std::unique_ptr<Regressor> train_xgboost_kind(const std::vector<FeatureVector>& x, const std::vector<float>& y,
                                              const StateGroups& groups, const RegressorConfig& config,
                                              std::uint64_t seed, int threads) {
  return train_xgboost(x, y, config, seed, threads, groups);
}

}  // namespace

const std::vector<RegressorKind>& regressor_kinds() {
  static const std::vector<RegressorKind> kinds = {
      {"random_forest", "dlib random forest (the paper's learner)", train_forest_kind, load_dlib_forest},
      {"xgboost_forest", "XGBoost in random-forest mode", train_xgboost_kind, load_xgboost},
      {"xgboost_boosted", "XGBoost gradient-boosted trees (the default)", train_xgboost_kind, load_xgboost},
  };
  return kinds;
}

const RegressorKind& find_regressor_kind(const std::string& name, const std::string& field) {
  std::string known;
  for (const RegressorKind& k : regressor_kinds()) {
    if (k.name == name) return k;
    known += (known.empty() ? "" : ", ") + k.name;
  }
  throw InputError(field + ": unknown regressor kind '" + name + "' (known: " + known + ")");
}

}  // namespace explore
