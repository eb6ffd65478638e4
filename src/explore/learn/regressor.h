#pragma once
// The regressor behind QModel. Each library-backed kind implements this interface in its own file, with
// its parameter group (a RegressorParams) unless it shares one, and registers a trainer, a loader and
// the group with one line in learn/regressor_registry.cpp.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "explore/core/param_visitor.h"
#include "explore/learn/features.h"

namespace explore {

/// One group of regressor parameters (train.<group>.*). A kind names the group it reads in its registry
/// line (learn/regressor_registry.cpp); every registered group is read, validated and recorded whatever
/// the kind, as train.forest.* is with xgboost_boosted, so that a config may set both.
class RegressorParams {
 public:
  virtual ~RegressorParams() = default;
  virtual std::unique_ptr<RegressorParams> clone() const = 0;
  /// Every parameter, once, in the order of the docs (docs/CONFIG.md), with its key under train.<group>
  /// (reading the config, recording the resolved values: experiment/config_params.h).
  virtual void visit(ParamVisitor& visitor) = 0;
  /// Throws InputError naming the key as `section` + group + "." + key (section e.g. "train."); `kind` is
  /// the configured regressor (section + "regressor"), for a setting that only some kinds support.
  virtual void validate(const std::string& section, const std::string& kind) const = 0;
};

/// The clone() that every group's struct needs, written once.
template <class Derived>
class RegressorParamsBase : public RegressorParams {
 public:
  std::unique_ptr<RegressorParams> clone() const override {
    return std::make_unique<Derived>(static_cast<const Derived&>(*this));
  }
};

/// train.forest.*: random_forest and xgboost_forest.
struct ForestConfig : RegressorParamsBase<ForestConfig> {
  static constexpr const char* kGroup = "forest";
  int trees = 50;                ///< number of trees
  int min_samples_per_leaf = 5;  ///< a node with fewer samples becomes a leaf
  double feature_fraction =
      1.0 / 3.0;       ///< fraction of the features (kFeatureCount) tried at each split (as in Breiman's RF)
  int max_depth = 20;  ///< xgboost kinds only (dlib grows trees until min_samples_per_leaf)
  void visit(ParamVisitor& v) override;
  void validate(const std::string& section, const std::string& kind) const override;
};

/// train.boost.*: xgboost_boosted.
struct BoostConfig : RegressorParamsBase<BoostConfig> {
  static constexpr const char* kGroup = "boost";
  int rounds = 100;            ///< boosting rounds (xgboost_boosted)
  double learning_rate = 0.1;  ///< shrinkage
  int max_depth = 6;
  double subsample = 0.8;  ///< row subsampling per round
  /// What the trees fit. "squared_error": the label itself (Q or its per-state advantage). "pairwise":
  /// only the order of the actions within each state (RankNet's logistic loss on pairs of rows of the
  /// same state, each pair weighted by its label difference over the state's label spread), since the
  /// policy only takes the argmax within a state. Needs the rows' state groups (xgboost_boosted only).
  std::string objective = "squared_error";
  int pairs_per_row = 8;  ///< pairwise: partners drawn per row and round, from the row's state
  void visit(ParamVisitor& v) override;
  void validate(const std::string& section, const std::string& kind) const override;
};

/// The regressor's kind and every registered parameter group (train.regressor, train.<group>.*).
/// Copies are deep.
class RegressorConfig {
 public:
  /// The default kind, and each group of the registry with its defaults.
  RegressorConfig();
  RegressorConfig(const RegressorConfig& other);
  RegressorConfig& operator=(const RegressorConfig& other);
  RegressorConfig(RegressorConfig&&) noexcept = default;
  RegressorConfig& operator=(RegressorConfig&&) noexcept = default;
  ~RegressorConfig();

  /// "xgboost_boosted" (gradient-boosted trees, the default: as accurate as the forest on held-out Q,
  /// 5x faster to train and predict, and the best policy in docs/LEARNING.md), "random_forest" (dlib,
  /// the paper's learner) or "xgboost_forest" (XGBoost in random-forest mode).
  std::string kind = "xgboost_boosted";

  /// The group named `name`; std::logic_error for a group no registered kind reads.
  RegressorParams& group(const std::string& name);
  const RegressorParams& group(const std::string& name) const;
  /// A group by its struct: params<ForestConfig>().trees.
  template <class P>
  P& params() {
    return dynamic_cast<P&>(group(P::kGroup));
  }
  template <class P>
  const P& params() const {
    return dynamic_cast<const P&>(group(P::kGroup));
  }
  /// Every group with its name, in registry order.
  const std::vector<std::pair<std::string, std::unique_ptr<RegressorParams>>>& groups() const { return groups_; }

 private:
  std::vector<std::pair<std::string, std::unique_ptr<RegressorParams>>> groups_;
};

/// Throws InputError for an unknown kind or a group's bad value (prefix e.g. "train.").
void validate(const RegressorConfig& config, const std::string& prefix);

class Regressor {
 public:
  virtual ~Regressor() = default;
  /// Predicts n rows; must be safe to call from several threads at once.
  virtual void predict(const FeatureVector* rows, std::size_t n, double* out) const = 0;
  /// Library bytes of the trained model (wrapped by QModel in a checked file).
  virtual std::string serialize() const = 0;
  /// The features it reads: the first width() of each row (kFeatureCountBeforeRoutes or kFeatureCount;
  /// features.h, feature_width).
  virtual int width() const = 0;
};

/// The rows of one state (a decision) are contiguous: `groups` holds the number of rows of each state in
/// row order (they sum to the row count), or is empty when the states are not known. Only ranking
/// objectives use it.
using StateGroups = std::vector<std::uint32_t>;

/// A regressor kind of the registry (learn/regressor_registry.cpp): `train` fits one on (x, y) with
/// the config (its group: config.params<P>()) and seed (`threads` > 0 caps the library's training threads) on
/// the first `width` features of each row, `load`
/// reads the bytes its serialize() wrote and throws InputError(`origin` + ...) for bytes it cannot read.
struct RegressorKind {
  std::string name;                                   ///< the train.regressor value
  std::string description;                            ///< for docs and error messages
  std::string params_group;                           ///< the train.<group>.* it reads (kinds may share one)
  std::unique_ptr<RegressorParams> (*make_params)();  ///< that group's defaults
  std::unique_ptr<Regressor> (*train)(const std::vector<FeatureVector>& x, const std::vector<float>& y,
                                      const StateGroups& groups, const RegressorConfig& config, std::uint64_t seed,
                                      int threads, int width);
  std::unique_ptr<Regressor> (*load)(const std::string& bytes, const std::string& origin);
};

/// Every registered kind, in registration order.
const std::vector<RegressorKind>& regressor_kinds();
/// The kind named `name`; throws InputError naming `field` and listing the known kinds otherwise.
const RegressorKind& find_regressor_kind(const std::string& name, const std::string& field);

/// dlib random forest (learn/dlib_forest.cpp).
std::unique_ptr<Regressor> train_dlib_forest(const std::vector<FeatureVector>& x, const std::vector<float>& y,
                                             const ForestConfig& config, std::uint64_t seed, int width = kFeatureCount);
/// Throws InputError(`origin` + ...) for bytes it cannot read, or of a forest of another width.
std::unique_ptr<Regressor> load_dlib_forest(const std::string& bytes, const std::string& origin);

/// XGBoost, config.kind "xgboost_forest" or "xgboost_boosted" (learn/xgboost_regressor.cpp). Deterministic
/// for a seed whatever the thread count; `threads` > 0 sets XGBoost's nthread for training (tests compare
/// 1 with 2), 0 leaves XGBoost's default (all cores). The "pairwise" objective needs `groups`.
std::unique_ptr<Regressor> train_xgboost(const std::vector<FeatureVector>& x, const std::vector<float>& y,
                                         const RegressorConfig& config, std::uint64_t seed, int threads = 0,
                                         const StateGroups& groups = {}, int width = kFeatureCount);
/// Either xgboost kind (the model bytes say which). Throws InputError(`origin` + ...) for bytes it cannot read.
std::unique_ptr<Regressor> load_xgboost(const std::string& bytes, const std::string& origin);

}  // namespace explore
