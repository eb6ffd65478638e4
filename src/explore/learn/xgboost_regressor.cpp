// XGBoost regressors through its C API (libxgboost 1.7): "xgboost_forest" (random-forest mode: one
// boosting round of forest.trees parallel trees on bootstrap-like row samples) and "xgboost_boosted"
// (gradient-boosted trees). Both fit reg:squarederror's gradients with tree_method=hist; boosted trees
// can instead fit a pairwise ranking loss within each state (train.boost.objective: pairwise).
//
// Determinism. XGBoost's hist (and exact) builders sum gradients per node and per histogram bin in
// per-thread buffers that are then reduced, so with arbitrary float gradients the sums -- and hence the
// stored leaf weights, gains and sometimes the splits -- depend on the thread count (the maintainers
// call single-node training reproducible "given the same ... threads"). We therefore compute the
// squared-error gradients ourselves (grad = margin - y, hess = 1, exactly reg:squarederror's) and round
// each gradient onto a fixed-point grid m · 2^-k with |m| <= 2^23 (k chosen from the largest |residual|
// of the round, so the rounding error is below 2^-24 of it; the pairwise objective's gradients and
// hessians are rounded the same way). Every such value is an exact float, and every
// sum of up to 2^29 of them is exact in double, the precision of XGBoost's histograms and node
// statistics: the reduction order no longer matters and the model is bit-identical for any nthread.
// (With XGBoost's own gradients the models were also identical for nthread 1 and 2 on every data set we
// tried, because double sums of float gradients are rarely inexact; the rounding makes it a guarantee.)
// Row subsampling (RandomReplace with jump-ahead) and column sampling (seeded from "seed") are already
// independent of the thread count. tests/xgboost_test.cpp checks nthread = 1 against nthread = 2.
//
// Prediction uses XGBoosterPredictFromDense (in-place prediction). In 1.7 it writes into a
// per-thread, per-booster buffer (Learner::GetThreadLocal) and only takes a lock in Configure() while
// the booster still needs configuring; we configure it (one prediction) before the regressor is shared,
// so concurrent calls from worker threads are safe without a mutex. The booster predicts with
// nthread = 1: callers already run one prediction per worker thread, and an OpenMP team per call
// would oversubscribe the cores for batches of a few hundred rows (see docs/LEARNING-REGRESSORS.md).
#include <xgboost/c_api.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "explore/error.h"
#include "explore/core/rng.h"
#include "explore/learn/regressor.h"

namespace explore {
namespace {

std::string last_error() {
  const char* e = XGBGetLastError();
  std::string s = e ? e : "unknown error";
  if (s.size() > 200) s = s.substr(0, 200) + "...";
  return s;
}

/// For calls that fail only through a bug or an exhausted machine.
void check(int rc, const char* what) {
  if (rc != 0) throw std::runtime_error(std::string("xgboost: ") + what + ": " + last_error());
}

struct DMatrixDeleter {
  void operator()(void* h) const { XGDMatrixFree(h); }
};
struct BoosterDeleter {
  void operator()(void* h) const { XGBoosterFree(h); }
};
using DMatrixPtr = std::unique_ptr<void, DMatrixDeleter>;
using BoosterPtr = std::unique_ptr<void, BoosterDeleter>;

BoosterPtr new_booster(DMatrixHandle* cache, bst_ulong n) {
  BoosterHandle h = nullptr;
  check(XGBoosterCreate(cache, n, &h), "XGBoosterCreate");
  BoosterPtr b(h);
  check(XGBoosterSetParam(h, "verbosity", "1"), "verbosity");  // warnings only
  return b;
}

void set(BoosterHandle h, const char* name, const std::string& value) {
  check(XGBoosterSetParam(h, name, value.c_str()), name);
}

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// Predict configuration for in-place prediction: plain values of every tree; "missing" NaN as in training.
constexpr const char* kPredictConfig =
    R"({"type": 0, "training": false, "iteration_begin": 0, "iteration_end": 0, "strict_shape": false, )"
    R"("cache_id": 0, "missing": NaN})";

class XGBoostRegressor : public Regressor {
 public:
  XGBoostRegressor(BoosterPtr booster, int width) : booster_(std::move(booster)), width_(width) {
    // Predict single-threaded (see the header comment); this does not change the saved model.
    set(booster_.get(), "nthread", "1");
    // Configure now, before the booster is shared between threads.
    FeatureVector zero{};
    double out;
    predict_or_throw(&zero, 1, &out);
  }

  void predict(const FeatureVector* rows, std::size_t n, double* out) const override {
    if (n == 0) return;
    predict_or_throw(rows, n, out);
  }

  std::string serialize() const override {
    bst_ulong len = 0;
    const char* data = nullptr;
    check(XGBoosterSaveModelToBuffer(booster_.get(), R"({"format": "ubj"})", &len, &data), "save model");
    return std::string(data, static_cast<std::size_t>(len));
  }

  BoosterHandle handle() const { return booster_.get(); }
  int width() const override { return width_; }

 private:
  void predict_or_throw(const FeatureVector* rows, std::size_t n, double* out) const {
    static_assert(sizeof(FeatureVector) == kFeatureCount * sizeof(float), "rows must be contiguous floats");
    // __array_interface__ of the caller's rows: row-major float32 (little-endian), read-only, no copy; the
    // first width_ columns of rows of kFeatureCount floats.
    char array[224];
    std::snprintf(array, sizeof array,
                  R"({"data": [%llu, true], "shape": [%zu, %d], "strides": [%zu, %zu], "typestr": "<f4", )"
                  R"("version": 3})",
                  static_cast<unsigned long long>(reinterpret_cast<std::uintptr_t>(rows)), n, width_,
                  sizeof(FeatureVector), sizeof(float));
    const bst_ulong* shape = nullptr;
    bst_ulong dim = 0;
    const float* result = nullptr;
    check(XGBoosterPredictFromDense(booster_.get(), array, kPredictConfig, nullptr, &shape, &dim, &result), "predict");
    for (std::size_t r = 0; r < n; ++r) out[r] = result[r];
  }

  BoosterPtr booster_;
  int width_;
};

/// Rounds each value onto the grid m · 2^-k, |m| <= 2^23, with k from the largest |value|: XGBoost's sums
/// of them are then exact (see the header).
void quantize(const std::vector<double>& v, std::vector<float>& out) {
  double max_abs = 0;
  for (double x : v) max_abs = std::max(max_abs, std::fabs(x));
  out.assign(v.size(), 0.0f);
  if (!(max_abs > 0) || !std::isfinite(max_abs)) return;
  int e = 0;
  std::frexp(max_abs, &e);  // max_abs < 2^e
  const double scale = std::ldexp(1.0, 23 - e), inv = std::ldexp(1.0, e - 23);
  for (std::size_t i = 0; i < v.size(); ++i)
    out[i] = static_cast<float>(std::round(v[i] * scale) * inv);  // exact in float
}

/// Gradients of ½(margin − y)², reg:squarederror's (hess = 1 is exact already).
void squared_error_gradients(const float* margin, const std::vector<float>& y, std::vector<float>& grad) {
  std::vector<double> r(y.size());
  for (std::size_t i = 0; i < y.size(); ++i) r[i] = static_cast<double>(margin[i]) - static_cast<double>(y[i]);
  quantize(r, grad);
}

/// The "pairwise" objective's gradients: per row, `pairs` partners drawn uniformly from the other rows
/// of its state; for each pair with y_hi > y_lo the logistic loss w · log(1 + exp(-(s_hi - s_lo))), w =
/// |y_hi - y_lo| / (the state's mean absolute deviation of y), so that pairs whose Q differs more count
/// more and every state weighs alike whatever the scale of its labels. States whose labels are all equal
/// carry no pair.
void pairwise_gradients(const float* margin, const std::vector<float>& y, const StateGroups& groups, int pairs,
                        std::uint64_t seed, std::vector<float>& grad, std::vector<float>& hess) {
  std::vector<double> g(y.size(), 0.0), h(y.size(), 0.0);
  Rng rng(seed);
  std::size_t begin = 0;
  for (const std::uint32_t size : groups) {
    const std::size_t end = begin + size;
    double mean = 0, spread = 0;
    for (std::size_t i = begin; i < end; ++i) mean += y[i];
    mean /= std::max<double>(1, size);
    for (std::size_t i = begin; i < end; ++i) spread += std::fabs(y[i] - mean);
    spread /= std::max<double>(1, size);
    if (size >= 2 && spread > 0) {
      for (std::size_t i = begin; i < end; ++i) {
        for (int k = 0; k < pairs; ++k) {
          std::size_t j = begin + rng.index(size - 1);
          if (j >= i) ++j;
          if (y[i] == y[j]) continue;
          const std::size_t hi = y[i] > y[j] ? i : j, lo = hi == i ? j : i;
          const double w = (static_cast<double>(y[hi]) - y[lo]) / spread;
          const double p =
              1.0 / (1.0 + std::exp(static_cast<double>(margin[hi]) - margin[lo]));  // sigmoid(-(s_hi - s_lo))
          g[hi] -= w * p, g[lo] += w * p;
          h[hi] += w * p * (1 - p), h[lo] += w * p * (1 - p);
        }
      }
    }
    begin = end;
  }
  quantize(g, grad);
  quantize(h, hess);
}

std::uint64_t xgboost_seed(std::uint64_t seed) {
  // XGBoost's "seed" is a signed integer; keep 31 bits of a mix of all 64.
  return (seed ^ (seed >> 31) ^ (seed >> 62)) & 0x7FFFFFFFull;
}

// ------------------------------------------------------------------------------------------------
// Checks of a model payload before XGBoost reads it. XGBoost's UBJSON reader resizes arrays to the
// counts in the bytes (about 400 TB for one typed array of a mutated model, found by
// fuzz/fuzz_model.cpp) and its loader and predictor follow parent and child indices and split features
// unchecked, so a payload is decoded here first (with every count bounded by the bytes left), and its
// trees are checked: as many array entries as nodes, children that form a tree with matching parents,
// split features within the feature vector, numerical splits only.

/// A JSON value for an error message: at most 40 characters, bytes that are not UTF-8 replaced (a plain
/// dump() of a decoded UBJSON string throws on them, found by fuzz/fuzz_model.cpp).
std::string shown(const nlohmann::json& j) {
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace).substr(0, 40);
}

[[noreturn]] void malformed(const std::string& origin, const std::string& why) {
  throw InputError(origin + ": malformed xgboost payload (" + why + ")");
}

/// UBJSON as XGBoost writes it (big-endian numbers; objects with 'L'-length keys; strings 'S' 'L' n;
/// arrays "[$<type>#L n" of fixed-size numbers, "[#L n" of values, or "[" ... "]").
class UbjDecoder {
 public:
  UbjDecoder(const std::string& bytes, const std::string& origin) : b_(bytes), origin_(origin) {}

  nlohmann::json document() {
    nlohmann::json j = value(next(), 0);
    return j;
  }

 private:
  [[noreturn]] void fail(const std::string& why) const {
    malformed(origin_, "UBJSON at byte " + std::to_string(at_) + ": " + why);
  }
  char next() {
    if (at_ >= b_.size()) fail("truncated");
    return b_[at_++];
  }
  std::uint64_t big_endian(int bytes) {
    if (b_.size() - at_ < static_cast<std::size_t>(bytes)) fail("truncated");
    std::uint64_t v = 0;
    for (int i = 0; i < bytes; ++i) v = (v << 8) | static_cast<unsigned char>(b_[at_++]);
    return v;
  }
  static int number_size(char type) {
    switch (type) {
      case 'i':
      case 'U':
        return 1;
      case 'I':
        return 2;
      case 'l':
      case 'd':
        return 4;
      case 'L':
      case 'D':
        return 8;
      default:
        return 0;
    }
  }
  nlohmann::json number(char type) {
    const std::uint64_t raw = big_endian(number_size(type));
    switch (type) {
      case 'i':
        return static_cast<std::int8_t>(raw);
      case 'U':
        return static_cast<std::uint8_t>(raw);
      case 'I':
        return static_cast<std::int16_t>(raw);
      case 'l':
        return static_cast<std::int32_t>(raw);
      case 'L':
        return static_cast<std::int64_t>(raw);
      case 'd': {
        const std::uint32_t r = static_cast<std::uint32_t>(raw);
        float f;
        std::memcpy(&f, &r, 4);
        return f;
      }
      default: {
        double d;
        std::memcpy(&d, &raw, 8);
        return d;
      }
    }
  }
  /// A length: 'L' and an int64 that the bytes left can hold at `min_bytes` each.
  std::size_t length(std::size_t min_bytes) {
    if (next() != 'L') fail("expected an 'L' length");
    const std::uint64_t n = big_endian(8);
    if (n > (b_.size() - at_) / min_bytes) fail("a length of " + std::to_string(n) + " exceeds the bytes left");
    return static_cast<std::size_t>(n);
  }
  std::string text() {
    const std::size_t n = length(1);
    std::string out = b_.substr(at_, n);
    at_ += n;
    return out;
  }
  nlohmann::json value(char type, int depth) {
    if (depth > 32) fail("nested too deeply");
    if (number_size(type) > 0) return number(type);
    switch (type) {
      case 'Z':
        return nullptr;
      case 'T':
        return true;
      case 'F':
        return false;
      case 'S':
        return text();
      case '[': {
        nlohmann::json a = nlohmann::json::array();
        if (at_ < b_.size() && b_[at_] == '$') {
          ++at_;
          const char element = next();
          const int size = number_size(element);
          if (size == 0) fail("typed array of a non-numeric type");
          if (next() != '#') fail("typed array without a count");
          const std::size_t n = length(static_cast<std::size_t>(size));
          for (std::size_t i = 0; i < n; ++i) a.push_back(number(element));
        } else if (at_ < b_.size() && b_[at_] == '#') {
          ++at_;
          const std::size_t n = length(1);
          for (std::size_t i = 0; i < n; ++i) a.push_back(value(next(), depth + 1));
        } else {
          for (char c = next(); c != ']'; c = next()) a.push_back(value(c, depth + 1));
        }
        return a;
      }
      case '{': {
        nlohmann::json o = nlohmann::json::object();
        while (at_ < b_.size() && b_[at_] != '}') {
          const std::string key = text();
          o[key] = value(next(), depth + 1);
        }
        next();  // '}'
        return o;
      }
      default:
        fail(std::string("unsupported type marker '") + type + "'");
    }
  }

  const std::string& b_;
  const std::string& origin_;
  std::size_t at_ = 0;
};

/// The depth of a JSON document, counted up to `limit` + 1 (so the walk is bounded too).
int depth_of(const nlohmann::json& j, int limit) {
  if (limit < 0 || !j.is_structured()) return 0;
  int d = 0;
  for (const auto& item : j) d = std::max(d, depth_of(item, limit - 1));
  return d + 1;
}

/// An integer stored as XGBoost stores parameters: a decimal string.
long long int_param(const nlohmann::json& j, const char* key, const std::string& origin) {
  if (!j.is_object() || !j.contains(key) || !j.at(key).is_string()) malformed(origin, std::string("no ") + key);
  const std::string& s = j.at(key).get_ref<const std::string&>();
  if (s.empty() || s.size() > 12 || s.find_first_not_of("0123456789") != std::string::npos)
    malformed(origin, std::string(key) + " '" + s.substr(0, 20) + "'");
  return std::stoll(s);
}

const nlohmann::json& member(const nlohmann::json& j, const char* key, const std::string& origin) {
  if (!j.is_object() || !j.contains(key)) malformed(origin, std::string("no ") + key);
  return j.at(key);
}

/// The trees of a gbtree model: see the comment above UbjDecoder.
void check_xgboost_model(const nlohmann::json& doc, const std::string& origin) {
  const auto& learner = member(doc, "learner", origin);
  const auto& param = member(learner, "learner_model_param", origin);
  const long long width = int_param(param, "num_feature", origin);
  if (width != kFeatureCountBeforeRoutes && width != kFeatureCount)
    throw InputError(origin + ": xgboost model expects " + std::to_string(width) + " features, not " +
                     std::to_string(kFeatureCountBeforeRoutes) + " or " + std::to_string(kFeatureCount));
  if (param.contains("num_class") && int_param(param, "num_class", origin) > 1)
    malformed(origin, "a multi-class model");
  if (param.contains("num_target") && int_param(param, "num_target", origin) != 1)
    malformed(origin, "num_target is not 1");
  const auto& booster = member(learner, "gradient_booster", origin);
  const auto& name = member(booster, "name", origin);
  if (name != "gbtree") malformed(origin, "booster " + shown(name) + " is not supported (gbtree is)");
  const auto& model = member(booster, "model", origin);
  const auto& trees = member(model, "trees", origin);
  const auto& info = member(model, "tree_info", origin);
  const long long num_trees = int_param(member(model, "gbtree_model_param", origin), "num_trees", origin);
  if (!trees.is_array() || !info.is_array() || static_cast<long long>(trees.size()) != num_trees ||
      info.size() != trees.size())
    malformed(origin, "tree count does not match num_trees");
  for (const auto& group : info)
    if (group != 0) malformed(origin, "tree_info names an output group other than 0");
  for (std::size_t t = 0; t < trees.size(); ++t) {
    const auto& tree = trees[t];
    const std::string at = "tree " + std::to_string(t);
    const auto& tp = member(tree, "tree_param", origin);
    const long long n = int_param(tp, "num_nodes", origin);
    if (n < 1) malformed(origin, at + " has no nodes");
    if (int_param(tp, "size_leaf_vector", origin) != 0) malformed(origin, at + " has leaf vectors");
    if (int_param(tp, "num_deleted", origin) != 0) malformed(origin, at + " has deleted nodes");
    for (const char* key : {"left_children", "right_children", "parents", "split_indices", "split_conditions",
                            "default_left", "base_weights", "loss_changes", "sum_hessian", "split_type"}) {
      const auto& a = member(tree, key, origin);
      if (!a.is_array() || static_cast<long long>(a.size()) != n)
        malformed(origin, at + " " + key + " has the wrong size");
      for (const auto& v : a)
        if (!v.is_number()) malformed(origin, at + " " + key + " holds a non-number");
    }
    for (const char* key : {"categories", "categories_nodes", "categories_segments", "categories_sizes"})
      if (tree.contains(key) && !(tree.at(key).is_array() && tree.at(key).empty()))
        malformed(origin, at + " has categorical splits");
    const auto& left = tree.at("left_children");
    const auto& right = tree.at("right_children");
    const auto& parents = tree.at("parents");
    const auto& split = tree.at("split_indices");
    const auto& type = tree.at("split_type");
    for (long long i = 0; i < n; ++i) {
      const double f = split[i].get<double>(), d = tree.at("default_left")[i].get<double>();
      if (!(f >= 0 && f < static_cast<double>(width) && f == std::floor(f)))
        malformed(origin, at + " node " + std::to_string(i) + " splits on feature " + shown(split[i]));
      if (d != 0 && d != 1)
        malformed(origin, at + " node " + std::to_string(i) + " has default_left " + shown(tree.at("default_left")[i]));
    }
    // XGBoost rebuilds each node's parent link from "parents" (an index past the nodes crashed its
    // RegTree::LoadModel, found by fuzz/fuzz_model.cpp); the root's parent is stored as 2^31 - 1.
    if (parents[0] != 2147483647) malformed(origin, at + " root has parent " + shown(parents[0]));
    // Every node is reached exactly once from the root: a tree, and every walk ends at a leaf.
    std::vector<char> seen(static_cast<std::size_t>(n), 0);
    std::vector<long long> stack = {0};
    seen[0] = 1;
    long long reached = 1;
    while (!stack.empty()) {
      const long long i = stack.back();
      stack.pop_back();
      const auto l = left[i].get<double>(), r = right[i].get<double>();
      if (l == -1 && r == -1) continue;  // a leaf
      if (type[i] != 0) malformed(origin, at + " has a categorical split");
      for (const double c : {l, r}) {
        if (!(c >= 1 && c < static_cast<double>(n) && c == std::floor(c)) || seen[static_cast<std::size_t>(c)])
          malformed(origin,
                    at + " node " + std::to_string(i) + " has child " + std::to_string(static_cast<long long>(c)));
        if (parents[static_cast<std::size_t>(c)] != i)
          malformed(origin, at + " node " + std::to_string(static_cast<long long>(c)) + " has parent " +
                                shown(parents[static_cast<std::size_t>(c)]) + ", not " + std::to_string(i));
        seen[static_cast<std::size_t>(c)] = 1;
        ++reached;
        stack.push_back(static_cast<long long>(c));
      }
    }
    if (reached != n) malformed(origin, at + " has nodes that are not part of the tree");
  }
}

}  // namespace

void BoostConfig::visit(ParamVisitor& v) {
  v("rounds", rounds);
  v("learning_rate", learning_rate);
  v("max_depth", max_depth);
  v("subsample", subsample);
  v("objective", objective);
  v("pairs_per_row", pairs_per_row);
}

void BoostConfig::validate(const std::string& section, const std::string& kind) const {
  const std::string prefix = section + kGroup + ".";
  if (rounds < 1 || rounds > 100000) throw InputError(prefix + "rounds: must be in [1, 100000]");
  if (!(learning_rate > 0 && learning_rate <= 1)) throw InputError(prefix + "learning_rate: must be in (0, 1]");
  if (max_depth < 1 || max_depth > 64) throw InputError(prefix + "max_depth: must be in [1, 64]");
  if (!(subsample > 0 && subsample <= 1)) throw InputError(prefix + "subsample: must be in (0, 1]");
  if (objective != "squared_error" && objective != "pairwise")
    throw InputError(prefix + "objective: must be 'squared_error' or 'pairwise'");
  const std::string regressor = section + "regressor";
  if (objective == "pairwise" && kind != "xgboost_boosted")
    throw InputError(prefix + "objective: 'pairwise' needs " + regressor + ": xgboost_boosted, not '" + kind + "'");
  if (pairs_per_row < 1 || pairs_per_row > 1000) throw InputError(prefix + "pairs_per_row: must be in [1, 1000]");
}

std::unique_ptr<Regressor> train_xgboost(const std::vector<FeatureVector>& x, const std::vector<float>& y,
                                         const RegressorConfig& config, std::uint64_t seed, int threads,
                                         const StateGroups& groups, int width) {
  const bool forest = config.kind == "xgboost_forest";
  const bool pairwise = !forest && config.params<BoostConfig>().objective == "pairwise";
  if (!forest && config.kind != "xgboost_boosted") throw std::logic_error("train_xgboost: kind " + config.kind);
  if (x.empty() || x.size() != y.size()) throw std::logic_error("train_xgboost: empty or mismatched data");
  if (x.size() >= (std::size_t{1} << 29)) throw InputError("xgboost: more than 2^29 training rows");
  for (float v : y)
    if (!std::isfinite(v)) throw InputError("xgboost: non-finite training label");
  if (pairwise) {
    std::size_t rows = 0;
    for (std::uint32_t g : groups) rows += g;
    if (rows != x.size())
      throw std::logic_error("train_xgboost: the pairwise objective needs state groups covering every row");
  }
  const bst_ulong n = static_cast<bst_ulong>(x.size());

  if (width != kFeatureCountBeforeRoutes && width != kFeatureCount) throw std::logic_error("train_xgboost: width");
  // The rows' first `width` columns, contiguous (a copy only when that is not every feature).
  std::vector<float> narrow;
  const float* rows = x.front().data();
  if (width < kFeatureCount) {
    narrow.reserve(x.size() * static_cast<std::size_t>(width));
    for (const FeatureVector& f : x) narrow.insert(narrow.end(), f.begin(), f.begin() + width);
    rows = narrow.data();
  }
  DMatrixHandle dm = nullptr;
  check(XGDMatrixCreateFromMat(rows, n, static_cast<bst_ulong>(width), std::numeric_limits<float>::quiet_NaN(), &dm),
        "XGDMatrixCreateFromMat");
  DMatrixPtr dtrain(dm);
  check(XGDMatrixSetFloatInfo(dm, "label", y.data(), n), "labels");

  BoosterPtr booster = new_booster(&dm, 1);
  BoosterHandle h = booster.get();
  // The mean label as the starting margin (XGBoost 1.7 would start at 0.5), summed in a fixed order;
  // a ranking only orders the scores within a state, so it starts at 0.
  double mean = 0;
  for (float v : y) mean += v;
  mean = pairwise ? 0.0 : mean / static_cast<double>(y.size());
  set(h, "objective", "reg:squarederror");
  set(h, "base_score", num(static_cast<float>(mean)));
  set(h, "tree_method", "hist");
  set(h, "seed", std::to_string(xgboost_seed(seed)));
  if (threads > 0) set(h, "nthread", std::to_string(threads));
  int rounds = 1;
  if (forest) {
    const ForestConfig& f = config.params<ForestConfig>();
    set(h, "num_parallel_tree", std::to_string(f.trees));
    set(h, "learning_rate", "1");
    set(h, "subsample", "0.632");
    set(h, "colsample_bynode", num(f.feature_fraction));
    set(h, "max_depth", std::to_string(f.max_depth));
    set(h, "min_child_weight", std::to_string(f.min_samples_per_leaf));
    // Leaves are (nearly) plain means of their samples, as in a random forest; xgboost.XGBRFRegressor's default.
    set(h, "lambda", "1e-5");
  } else {
    const BoostConfig& b = config.params<BoostConfig>();
    rounds = b.rounds;
    set(h, "learning_rate", num(b.learning_rate));
    set(h, "max_depth", std::to_string(b.max_depth));
    set(h, "subsample", num(b.subsample));
  }

  std::vector<float> grad, hess(y.size(), 1.0f);
  for (int round = 0; round < rounds; ++round) {
    // Current margins of the training rows (XGBoost's prediction cache for this DMatrix).
    bst_ulong len = 0;
    const float* margin = nullptr;
    check(XGBoosterPredict(h, dm, /*option_mask=output margin*/ 1, 0, /*training=*/1, &len, &margin), "margins");
    if (len != n) throw std::runtime_error("xgboost: unexpected margin count");
    if (pairwise)
      pairwise_gradients(margin, y, groups, config.params<BoostConfig>().pairs_per_row,
                         derive_seed(seed, "pairs", {static_cast<std::uint64_t>(round)}), grad, hess);
    else
      squared_error_gradients(margin, y, grad);
    check(XGBoosterBoostOneIter(h, dm, grad.data(), hess.data(), n), "boost");
  }
  return std::make_unique<XGBoostRegressor>(std::move(booster), width);
}

std::unique_ptr<Regressor> load_xgboost(const std::string& bytes, const std::string& origin) {
  // Only our own UBJ (or JSON) models: both start with '{'. XGBoost's deprecated binary format would
  // read lengths from unchecked bytes, so it is refused before XGBoost sees it.
  if (bytes.size() < 2 || bytes.front() != '{')
    throw InputError(origin + ": malformed xgboost payload (not a UBJSON/JSON model)");
  // XGBoost takes JSON text when the first non-blank after '{' is '"', UBJSON when it is a letter.
  std::size_t first = 1;
  while (first < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[first]))) ++first;
  nlohmann::json doc;
  if (first < bytes.size() && bytes[first] == '"') {
    doc = nlohmann::json::parse(bytes, nullptr, false);
    if (doc.is_discarded()) throw InputError(origin + ": malformed xgboost payload (not valid JSON)");
    if (depth_of(doc, 32) > 32) malformed(origin, "JSON nested too deeply");
  } else if (first < bytes.size() && std::isalpha(static_cast<unsigned char>(bytes[first]))) {
    doc = UbjDecoder(bytes, origin).document();
  } else {
    throw InputError(origin + ": malformed xgboost payload (not a UBJSON/JSON model)");
  }
  check_xgboost_model(doc, origin);
  BoosterPtr booster = new_booster(nullptr, 0);
  if (XGBoosterLoadModelFromBuffer(booster.get(), bytes.data(), static_cast<bst_ulong>(bytes.size())) != 0)
    throw InputError(origin + ": malformed xgboost payload (" + last_error() + ")");
  bst_ulong features = 0;
  int rounds = 0;
  if (XGBoosterGetNumFeature(booster.get(), &features) != 0 || XGBoosterBoostedRounds(booster.get(), &rounds) != 0)
    throw InputError(origin + ": malformed xgboost payload (" + last_error() + ")");
  if (features != static_cast<bst_ulong>(kFeatureCountBeforeRoutes) &&
      features != static_cast<bst_ulong>(kFeatureCount))
    throw InputError(origin + ": xgboost model expects " + std::to_string(features) + " features, not " +
                     std::to_string(kFeatureCountBeforeRoutes) + " or " + std::to_string(kFeatureCount));
  if (rounds < 1) throw InputError(origin + ": xgboost model has no trees");
  try {
    return std::make_unique<XGBoostRegressor>(std::move(booster), static_cast<int>(features));
  } catch (const std::runtime_error& e) {
    throw InputError(origin + ": unusable xgboost model (" + std::string(e.what()).substr(0, 200) + ")");
  }
}

}  // namespace explore
