#include "explore/learn/q_model.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>

#include "explore/core/checked_file.h"
#include "explore/error.h"

namespace explore {

namespace {

void put_u32(std::string& s, std::uint32_t v) { s.append(reinterpret_cast<const char*>(&v), sizeof v); }

/// The features of every version-2 model file, in order (the builds before feature names were recorded).
const std::vector<std::string>& version2_features() {
  static const std::vector<std::string> names = {
      "ig_average_entropy", "ig_occlusion_aware", "ig_unobserved_voxel", "ig_rear_side_voxel", "ig_rear_side_entropy",
      "ig_proximity_count", "distance_rel_max",   "distance_rel_budget", "bearing_cos",        "bearing_sin",
      "heading_change_cos", "heading_change_sin", "travelled",           "remaining_budget",   "time",
      "unknown_visible_abs"};
  return names;
}

/// Throws unless `names` are this build's features, in order: all of them, or the first
/// kFeatureCountBeforeRoutes (a model that sees none of the later ones, features.h).
void check_features(const std::vector<std::string>& names, const std::string& path) {
  const std::size_t width =
      names.size() == static_cast<std::size_t>(kFeatureCountBeforeRoutes) ? names.size() : kFeatureCount;
  for (std::size_t i = 0; i < std::max<std::size_t>(names.size(), width); ++i) {
    const std::string model = i < names.size() ? "'" + names[i] + "'" : "none";
    const std::string build = i < width ? std::string("'") + feature_name(static_cast<int>(i)) + "'" : "none";
    if (model != build)
      throw InputError(path + ": the model was trained on " + std::to_string(names.size()) +
                       " features and this build computes " + std::to_string(kFeatureCount) + "; feature " +
                       std::to_string(i) + " is " + model + " in the model and " + build +
                       " here (retrain the model with this build)");
  }
}

}  // namespace

QModel QModel::train(const std::vector<FeatureVector>& x, const std::vector<float>& y, const RegressorConfig& config,
                     std::uint64_t seed, int threads, const FeatureMask& mask, const StateGroups& groups) {
  if (x.empty() || x.size() != y.size()) throw std::logic_error("QModel::train: empty or mismatched data");
  QModel m;
  m.kind_ = config.kind;
  m.mask_ = mask;
  const RegressorKind& kind = find_regressor_kind(config.kind, "train.regressor");
  const int width = feature_width(mask);  // the inputs of the earlier builds unless a later feature is seen
  if (mask == FeatureMask::all()) {
    m.impl_ = kind.train(x, y, groups, config, seed, threads, width);
  } else {
    std::vector<FeatureVector> masked = x;
    for (auto& row : masked) mask.apply(row);
    m.impl_ = kind.train(masked, y, groups, config, seed, threads, width);
  }
  return m;
}

double QModel::predict(const FeatureVector& f) const {
  FeatureVector row = f;
  mask_.apply(row);
  double out = 0;
  impl_->predict(&row, 1, &out);
  return out;
}

std::vector<double> QModel::predict(const std::vector<FeatureVector>& rows) const {
  std::vector<double> out(rows.size());
  if (rows.empty()) return out;
  if (mask_ == FeatureMask::all()) {
    impl_->predict(rows.data(), rows.size(), out.data());
  } else {
    std::vector<FeatureVector> masked = rows;
    for (auto& row : masked) mask_.apply(row);
    impl_->predict(masked.data(), masked.size(), out.data());
  }
  return out;
}

std::string QModel::payload_header(const std::string& kind, const FeatureMask& mask, const std::string& about) {
  // u32 kind length, kind, u32 feature count, per feature u32 name length, name and one byte (1: the
  // model sees it, 0: held at 0), u32 length and the `about` JSON text; the library bytes follow
  // (little-endian). The features are the regressor's inputs (feature_width), so a model that sees none
  // of the later features is written as the earlier builds wrote it.
  std::string payload;
  put_u32(payload, static_cast<std::uint32_t>(kind.size()));
  payload += kind;
  const int width = feature_width(mask);
  put_u32(payload, static_cast<std::uint32_t>(width));
  for (int i = 0; i < width; ++i) {
    const std::string name = feature_name(i);
    put_u32(payload, static_cast<std::uint32_t>(name.size()));
    payload += name;
    payload += static_cast<char>(mask.on[static_cast<std::size_t>(i)] ? 1 : 0);
  }
  put_u32(payload, static_cast<std::uint32_t>(about.size()));
  payload += about;
  return payload;
}

void QModel::save(const std::string& path) const {
  write_checked_file(path, "model", kFormatVersion, payload_header(kind_, mask_, about_) + impl_->serialize());
}

QModel QModel::load(const std::string& path) {
  std::uint32_t version = 0;
  const std::string payload = read_checked_file(path, "model", 2, kFormatVersion, version);
  auto u32_at = [&](std::size_t at) {
    if (payload.size() < at + 4) throw InputError(path + ": truncated model payload");
    std::uint32_t v;
    std::memcpy(&v, payload.data() + at, 4);
    return v;
  };
  const std::uint32_t kind_len = u32_at(0);
  if (kind_len > 64 || payload.size() < 8 + kind_len) throw InputError(path + ": malformed model payload");
  QModel m;
  m.kind_ = payload.substr(4, kind_len);
  const std::uint32_t features = u32_at(4 + kind_len);
  std::size_t at = 8 + kind_len;
  std::vector<std::string> names;
  if (version == 2) {
    if (features != version2_features().size())
      throw InputError(path + ": model expects " + std::to_string(features) + " features, version 2 models have " +
                       std::to_string(version2_features().size()));
    names = version2_features();
  } else {
    if (features > 4096)
      throw InputError(path + ": malformed model payload (" + std::to_string(features) + " features)");
    const std::size_t flag = version >= 4 ? 1 : 0;
    std::vector<bool> seen;
    for (std::uint32_t i = 0; i < features; ++i) {
      const std::uint32_t len = u32_at(at);
      if (len > 256 || payload.size() < at + 4 + len + flag) throw InputError(path + ": truncated model feature list");
      names.push_back(payload.substr(at + 4, len));
      if (flag) {
        const char on = payload[at + 4 + len];
        if (on != 0 && on != 1)
          throw InputError(path + ": malformed model feature list (flag of '" + names.back() + "')");
        seen.push_back(on == 1);
      }
      at += 4 + len + flag;
    }
    if (flag) {
      check_features(names, path);
      for (std::size_t i = 0; i < names.size(); ++i) m.mask_.on[i] = seen[i];  // the later ones stay off
    }
  }
  check_features(names, path);
  for (std::size_t i = names.size(); i < static_cast<std::size_t>(kFeatureCount); ++i) m.mask_.on[i] = false;
  if (version >= 5) {
    const std::uint32_t len = u32_at(at);
    if (len > (1u << 20) || payload.size() < at + 4 + len) throw InputError(path + ": truncated model description");
    m.about_ = payload.substr(at + 4, len);
    const nlohmann::json about = nlohmann::json::parse(m.about_, nullptr, false);
    if (about.is_discarded() || !about.is_object()) throw InputError(path + ": malformed model description");
    at += 4 + len;
  }
  m.impl_ = find_regressor_kind(m.kind_, path + ": regressor").load(payload.substr(at), path);
  if (m.impl_->width() != static_cast<int>(names.size()))
    throw InputError(path + ": the model lists " + std::to_string(names.size()) + " features and its " + m.kind_ +
                     " payload reads " + std::to_string(m.impl_->width()));
  return m;
}

std::shared_ptr<const QModel> QModel::load_shared(const std::string& path) {
  static std::mutex mutex;
  // Deliberately never destroyed: a model freed by static destructors at exit would run after
  // XGBoost's own static state is gone (a crash at exit, seen with xgboost_boosted).
  // A model file rewritten on disk (a Python user training and evaluating in one process, a node told
  // to reload) is loaded again: the cache keeps each path's size and modification time beside it.
  struct Entry {
    std::shared_ptr<const QModel> model;
    std::uintmax_t size = 0;
    std::filesystem::file_time_type written;
  };
  static auto* cache = new std::map<std::string, Entry>();
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  const auto written = ec ? std::filesystem::file_time_type{} : std::filesystem::last_write_time(path, ec);
  std::lock_guard<std::mutex> lock(mutex);
  Entry& slot = (*cache)[path];
  if (!slot.model || ec || slot.size != size || slot.written != written) {
    slot.model = std::make_shared<const QModel>(load(path));  // throws InputError for a missing or bad file
    slot.size = size, slot.written = written;
  }
  return slot.model;
}

}  // namespace explore
