#pragma once
// explore::Model, a trained ExpLOre model (model.bin of `explore train`, docs/LEARNING.md): the
// regressor that predicts the oracle's Q from the features of Environment::observe().
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "explore/error.h"
#include "explore/policy_plugin.h"

namespace explore {

class QModel;

class Model {
 public:
  /// Loads and checks a model file; throws InputError naming the file for a missing, corrupted or
  /// other-version file, or one trained on features this build does not compute.
  static Model load(const std::string& path);
  std::string kind() const;                        ///< the regressor: random_forest, xgboost_forest, ...
  std::size_t feature_count() const;               ///< columns of a row: Environment::feature_names().size()
  std::vector<std::string> features_seen() const;  ///< the features the model was trained on (others are ignored)
  /// Predicted Q of `n` rows of feature_count() floats each (row-major). Thread-safe. Cost: one
  /// regressor evaluation per row.
  std::vector<double> predict(const float* rows, std::size_t n) const;

 private:
  explicit Model(std::shared_ptr<const QModel> model) : model_(std::move(model)) {}
  std::shared_ptr<const QModel> model_;
};

/// The explore:MODEL_FILE family, for a hand-made PlannerConfig (PlannerConfig::policy_plugins;
/// Planner::from_config_file adds it): a learned policy runs the model file it names.
std::shared_ptr<const PolicyPlugin> learned_policies();

}  // namespace explore
