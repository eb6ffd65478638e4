// XGBoost regressors through its C API (libxgboost 1.7): "xgboost_forest" (random-forest mode: one
// boosting round of forest.trees parallel trees on bootstrap-like row samples) and "xgboost_boosted"
// (gradient-boosted trees). Both use reg:squarederror and tree_method=hist.
//
// Determinism. XGBoost's hist (and exact) builders sum gradients per node and per histogram bin in
// per-thread buffers that are then reduced, so with arbitrary float gradients the sums -- and hence the
// stored leaf weights, gains and sometimes the splits -- depend on the thread count (the maintainers
// call single-node training reproducible "given the same ... threads"). We therefore compute the
// squared-error gradients ourselves (grad = margin - y, hess = 1, exactly reg:squarederror's) and round
// each gradient onto a fixed-point grid m · 2^-k with |m| <= 2^23 (k chosen from the largest |residual|
// of the round, so the rounding error is below 2^-24 of it). Every such value is an exact float, and every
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
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "explore/core/error.h"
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
  explicit XGBoostRegressor(BoosterPtr booster) : booster_(std::move(booster)) {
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

 private:
  void predict_or_throw(const FeatureVector* rows, std::size_t n, double* out) const {
    static_assert(sizeof(FeatureVector) == kFeatureCount * sizeof(float), "rows must be contiguous floats");
    // __array_interface__ of the caller's rows: row-major float32 (little-endian), read-only, no copy.
    char array[192];
    std::snprintf(array, sizeof array,
                  R"({"data": [%llu, true], "shape": [%zu, %d], "typestr": "<f4", "version": 3})",
                  static_cast<unsigned long long>(reinterpret_cast<std::uintptr_t>(rows)), n, kFeatureCount);
    const bst_ulong* shape = nullptr;
    bst_ulong dim = 0;
    const float* result = nullptr;
    check(XGBoosterPredictFromDense(booster_.get(), array, kPredictConfig, nullptr, &shape, &dim, &result),
          "predict");
    for (std::size_t r = 0; r < n; ++r) out[r] = result[r];
  }

  BoosterPtr booster_;
};

/// Gradients of ½(margin − y)² rounded onto a grid that makes XGBoost's sums exact (see the header).
void quantized_gradients(const float* margin, const std::vector<float>& y, std::vector<float>& grad) {
  double max_abs = 0;
  for (std::size_t i = 0; i < y.size(); ++i)
    max_abs = std::max(max_abs, std::fabs(static_cast<double>(margin[i]) - static_cast<double>(y[i])));
  grad.assign(y.size(), 0.0f);
  if (!(max_abs > 0) || !std::isfinite(max_abs)) return;
  int e = 0;
  std::frexp(max_abs, &e);  // max_abs < 2^e
  const double scale = std::ldexp(1.0, 23 - e), inv = std::ldexp(1.0, e - 23);
  for (std::size_t i = 0; i < y.size(); ++i) {
    const double r = static_cast<double>(margin[i]) - static_cast<double>(y[i]);
    grad[i] = static_cast<float>(std::round(r * scale) * inv);  // |m| <= 2^23: exact in float
  }
}

std::uint64_t xgboost_seed(std::uint64_t seed) {
  // XGBoost's "seed" is a signed integer; keep 31 bits of a mix of all 64.
  return (seed ^ (seed >> 31) ^ (seed >> 62)) & 0x7FFFFFFFull;
}

}  // namespace

std::unique_ptr<Regressor> train_xgboost(const std::vector<FeatureVector>& x, const std::vector<float>& y,
                                         const RegressorConfig& config, std::uint64_t seed, int threads) {
  const bool forest = config.kind == "xgboost_forest";
  if (!forest && config.kind != "xgboost_boosted") throw std::logic_error("train_xgboost: kind " + config.kind);
  if (x.empty() || x.size() != y.size()) throw std::logic_error("train_xgboost: empty or mismatched data");
  if (x.size() >= (std::size_t{1} << 29)) throw InputError("xgboost: more than 2^29 training rows");
  for (float v : y)
    if (!std::isfinite(v)) throw InputError("xgboost: non-finite training label");
  const bst_ulong n = static_cast<bst_ulong>(x.size());

  DMatrixHandle dm = nullptr;
  check(XGDMatrixCreateFromMat(x.front().data(), n, kFeatureCount, std::numeric_limits<float>::quiet_NaN(), &dm),
        "XGDMatrixCreateFromMat");
  DMatrixPtr dtrain(dm);
  check(XGDMatrixSetFloatInfo(dm, "label", y.data(), n), "labels");

  BoosterPtr booster = new_booster(&dm, 1);
  BoosterHandle h = booster.get();
  // The mean label as the starting margin (XGBoost 1.7 would start at 0.5), summed in a fixed order.
  double mean = 0;
  for (float v : y) mean += v;
  mean /= static_cast<double>(y.size());
  set(h, "objective", "reg:squarederror");
  set(h, "base_score", num(static_cast<float>(mean)));
  set(h, "tree_method", "hist");
  set(h, "seed", std::to_string(xgboost_seed(seed)));
  if (threads > 0) set(h, "nthread", std::to_string(threads));
  int rounds = 1;
  if (forest) {
    const ForestConfig& f = config.forest;
    set(h, "num_parallel_tree", std::to_string(f.trees));
    set(h, "learning_rate", "1");
    set(h, "subsample", "0.632");
    set(h, "colsample_bynode", num(f.feature_fraction));
    set(h, "max_depth", std::to_string(f.max_depth));
    set(h, "min_child_weight", std::to_string(f.min_samples_per_leaf));
    // Leaves are (nearly) plain means of their samples, as in a random forest; xgboost.XGBRFRegressor's default.
    set(h, "lambda", "1e-5");
  } else {
    const BoostConfig& b = config.boost;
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
    quantized_gradients(margin, y, grad);
    check(XGBoosterBoostOneIter(h, dm, grad.data(), hess.data(), n), "boost");
  }
  return std::make_unique<XGBoostRegressor>(std::move(booster));
}

std::unique_ptr<Regressor> load_xgboost(const std::string& bytes, const std::string& origin) {
  // Only our own UBJ (or JSON) models: both start with '{'. XGBoost's deprecated binary format would
  // read lengths from unchecked bytes, so it is refused before XGBoost sees it.
  if (bytes.size() < 2 || bytes.front() != '{')
    throw InputError(origin + ": malformed xgboost payload (not a UBJSON/JSON model)");
  BoosterPtr booster = new_booster(nullptr, 0);
  if (XGBoosterLoadModelFromBuffer(booster.get(), bytes.data(), static_cast<bst_ulong>(bytes.size())) != 0)
    throw InputError(origin + ": malformed xgboost payload (" + last_error() + ")");
  bst_ulong features = 0;
  int rounds = 0;
  if (XGBoosterGetNumFeature(booster.get(), &features) != 0 || XGBoosterBoostedRounds(booster.get(), &rounds) != 0)
    throw InputError(origin + ": malformed xgboost payload (" + last_error() + ")");
  if (features != static_cast<bst_ulong>(kFeatureCount))
    throw InputError(origin + ": xgboost model expects " + std::to_string(features) + " features, not " +
                     std::to_string(kFeatureCount));
  if (rounds < 1) throw InputError(origin + ": xgboost model has no trees");
  try {
    return std::make_unique<XGBoostRegressor>(std::move(booster));
  } catch (const std::runtime_error& e) {
    throw InputError(origin + ": unusable xgboost model (" + std::string(e.what()).substr(0, 200) + ")");
  }
}

}  // namespace explore
