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
  /// Model file format version. Version 5 adds what the model is (`about`: how it was trained, as JSON
  /// text). Version 4 records the names of the features this build computes and, for each, whether the
  /// model sees it (FeatureMask); version 3 recorded the names only (every one seen), and version 2
  /// files are read as having the 16 features those builds computed. A file whose names differ from
  /// this build's is refused, naming the first difference. Other versions are refused.
  static constexpr std::uint32_t kFormatVersion = 5;

  /// Trains on (x, y); deterministic for a seed whatever the thread count. Requires x.size() == y.size() > 0.
  /// `threads` > 0 caps XGBoost's training threads (the run's thread setting; XGBoost's default of all
  /// cores was many times slower when other processes held a core); dlib's forest uses its own pool.
  /// The features that `mask` leaves out are held at 0, here and in every prediction. `groups`: the
  /// rows' states (regressor.h), needed by the "pairwise" objective.
  static QModel train(const std::vector<FeatureVector>& x, const std::vector<float>& y, const RegressorConfig& config,
                      std::uint64_t seed, int threads = 0, const FeatureMask& mask = FeatureMask::all(),
                      const StateGroups& groups = {});

  double predict(const FeatureVector& f) const;
  /// Predicts every row; thread-safe.
  std::vector<double> predict(const std::vector<FeatureVector>& rows) const;
  const std::string& kind() const { return kind_; }
  const FeatureMask& features() const { return mask_; }
  /// What the model is, as a JSON object's text: the label source (train.rollout), the label type, the
  /// actions labelled per state, the regressor and the oracle of its labels (learn/trainer.h,
  /// describe_training). "{}" for a file older than version 5, which did not record it.
  const std::string& about() const { return about_; }
  void set_about(std::string about) { about_ = std::move(about); }

  /// Saves in a checked container (kind "model": format version, regressor kind, the feature names in
  /// order, library bytes, checksum), atomically.
  void save(const std::string& path) const;
  /// Loads and checks a model file; throws InputError naming the file for a missing, truncated,
  /// corrupted or other-version file, an unknown regressor kind, or features other than the ones this
  /// build computes (the message lists the first difference).
  static QModel load(const std::string& path);
  /// The payload of a model file of this build before its library bytes: regressor kind, every feature
  /// name and whether the model sees it, and `about`. save() writes it; tests and fuzz targets wrap
  /// library bytes in it.
  static std::string payload_header(const std::string& kind, const FeatureMask& mask = FeatureMask::all(),
                                    const std::string& about = "{}");
  /// Loads once per path and shares the (read-only, thread-safe) model; a file whose size or
  /// modification time has changed since is loaded again (a model retrained in place is not served stale).
  static std::shared_ptr<const QModel> load_shared(const std::string& path);

 private:
  std::string kind_;
  FeatureMask mask_ = FeatureMask::all();
  std::string about_ = "{}";
  std::shared_ptr<const Regressor> impl_;
};

}  // namespace explore
