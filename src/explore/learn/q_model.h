#pragma once
// The regressor Q̂(features) ≈ Q^{π_OR}: a random forest (the paper's learner) from dlib.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "explore/learn/features.h"

namespace explore {

struct ForestConfig {
  int trees = 50;                       ///< number of trees
  int min_samples_per_leaf = 5;         ///< a node with fewer samples becomes a leaf
  double feature_fraction = 1.0 / 3.0;  ///< fraction of the 16 features tried at each split (as in Breiman's RF)
};

void validate(const ForestConfig& config, const std::string& prefix);

class QModel {
 public:
  /// Model file format version; files of other versions are refused with a clear error.
  static constexpr std::uint32_t kFormatVersion = 1;

  QModel();
  ~QModel();
  QModel(QModel&&) noexcept;
  QModel& operator=(QModel&&) noexcept;

  /// Trains on (x, y); deterministic for a seed, whatever the number of threads dlib uses (each tree
  /// has its own seed). Requires x.size() == y.size() > 0.
  static QModel train(const std::vector<FeatureVector>& x, const std::vector<float>& y, const ForestConfig& config,
                      std::uint64_t seed);
  double predict(const FeatureVector& f) const;

  /// Saves in a checked container (kind "model", version, feature count, checksum), atomically.
  void save(const std::string& path) const;
  /// Loads and checks a model file; throws InputError naming the file for a missing, truncated,
  /// corrupted or other-version file or one with the wrong feature count.
  static QModel load(const std::string& path);

  /// Loads once per path and shares the (read-only, thread-safe) model.
  static std::shared_ptr<const QModel> load_shared(const std::string& path);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace explore
