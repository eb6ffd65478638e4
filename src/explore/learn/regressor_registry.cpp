// The regressor registry: a new kind is one file implementing Regressor (with its train and load
// functions, and its parameter group unless it shares one) plus one line in the table below. Also the
// forest group that two kinds share, and RegressorConfig, built from the table's groups.
#include <algorithm>
#include <stdexcept>

#include "explore/error.h"
#include "explore/learn/regressor.h"

namespace explore {
namespace {

std::unique_ptr<Regressor> train_forest_kind(const std::vector<FeatureVector>& x, const std::vector<float>& y,
                                             const StateGroups&, const RegressorConfig& config, std::uint64_t seed, int,
                                             int width) {
  // dlib's forest uses its own thread pool
  return train_dlib_forest(x, y, config.params<ForestConfig>(), seed, width);
}

std::unique_ptr<Regressor> train_xgboost_kind(const std::vector<FeatureVector>& x, const std::vector<float>& y,
                                              const StateGroups& groups, const RegressorConfig& config,
                                              std::uint64_t seed, int threads, int width) {
  return train_xgboost(x, y, config, seed, threads, groups, width);
}

std::unique_ptr<RegressorParams> forest_params() { return std::make_unique<ForestConfig>(); }
std::unique_ptr<RegressorParams> boost_params() { return std::make_unique<BoostConfig>(); }

}  // namespace

void ForestConfig::visit(ParamVisitor& v) {
  v("trees", trees);
  v("min_samples_per_leaf", min_samples_per_leaf);
  v("feature_fraction", feature_fraction);
  v("max_depth", max_depth);
}

void ForestConfig::validate(const std::string& section, const std::string&) const {
  const std::string prefix = section + kGroup + ".";
  if (trees < 1 || trees > 10000) throw InputError(prefix + "trees: must be in [1, 10000]");
  if (min_samples_per_leaf < 1) throw InputError(prefix + "min_samples_per_leaf: must be at least 1");
  if (!(feature_fraction > 0 && feature_fraction <= 1))
    throw InputError(prefix + "feature_fraction: must be in (0, 1]");
  if (max_depth < 1 || max_depth > 64) throw InputError(prefix + "max_depth: must be in [1, 64]");
}

const std::vector<RegressorKind>& regressor_kinds() {
  static const std::vector<RegressorKind> kinds = {
      {"random_forest", "dlib random forest (the paper's learner)", ForestConfig::kGroup, forest_params,
       train_forest_kind, load_dlib_forest},
      {"xgboost_forest", "XGBoost in random-forest mode", ForestConfig::kGroup, forest_params, train_xgboost_kind,
       load_xgboost},
      {"xgboost_boosted", "XGBoost gradient-boosted trees (the default)", BoostConfig::kGroup, boost_params,
       train_xgboost_kind, load_xgboost},
  };
  return kinds;
}

RegressorConfig::RegressorConfig() {
  for (const RegressorKind& k : regressor_kinds()) {
    const bool have =
        std::any_of(groups_.begin(), groups_.end(), [&](const auto& g) { return g.first == k.params_group; });
    if (!have) groups_.emplace_back(k.params_group, k.make_params());
  }
}

RegressorConfig::RegressorConfig(const RegressorConfig& o) : kind(o.kind) {
  for (const auto& [name, params] : o.groups_) groups_.emplace_back(name, params->clone());
}

RegressorConfig& RegressorConfig::operator=(const RegressorConfig& o) {
  if (this != &o) *this = RegressorConfig(o);
  return *this;
}

RegressorConfig::~RegressorConfig() = default;

RegressorParams& RegressorConfig::group(const std::string& name) {
  return const_cast<RegressorParams&>(static_cast<const RegressorConfig&>(*this).group(name));
}

const RegressorParams& RegressorConfig::group(const std::string& name) const {
  for (const auto& [n, params] : groups_)
    if (n == name) return *params;
  throw std::logic_error("RegressorConfig: no parameter group '" + name + "'");
}

void validate(const RegressorConfig& c, const std::string& prefix) {
  find_regressor_kind(c.kind, prefix + "regressor");
  for (const auto& [name, params] : c.groups()) params->validate(prefix, c.kind);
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
