#pragma once
// The regressor Q̂(features) ≈ Q^{π_OR}, in a versioned, checked model file.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "explore/learn/features.h"
#include "explore/learn/regressor.h"

namespace explore {

class QModel {
 public:
  /// Model file format version. Version 3 records the names of the features the model was trained on;
  /// version 2 files (without them) are read as having the 16 features those builds computed. Other
  /// versions are refused with a clear error.
  static constexpr std::uint32_t kFormatVersion = 3;

  /// Trains on (x, y); deterministic for a seed whatever the thread count. Requires x.size() == y.size() > 0.
  /// `threads` > 0 caps XGBoost's training threads (the run's thread setting; XGBoost's default of all
  /// cores was many times slower when other processes held a core); dlib's forest uses its own pool.
  static QModel train(const std::vector<FeatureVector>& x, const std::vector<float>& y, const RegressorConfig& config,
                      std::uint64_t seed, int threads = 0);

  double predict(const FeatureVector& f) const;
  /// Predicts every row; thread-safe.
  std::vector<double> predict(const std::vector<FeatureVector>& rows) const;
  const std::string& kind() const { return kind_; }

  /// Saves in a checked container (kind "model": format version, regressor kind, the feature names in
  /// order, library bytes, checksum), atomically.
  void save(const std::string& path) const;
  /// Loads and checks a model file; throws InputError naming the file for a missing, truncated,
  /// corrupted or other-version file, an unknown regressor kind, or features other than the ones this
  /// build computes (the message lists the first difference).
  static QModel load(const std::string& path);
  /// Loads once per path and shares the (read-only, thread-safe) model.
  static std::shared_ptr<const QModel> load_shared(const std::string& path);

 private:
  std::string kind_;
  std::shared_ptr<const Regressor> impl_;
};

}  // namespace explore
