// Held-out comparison of the Q̂ regressor kinds on a data set written by `explore train`:
//   explore_bench_regressors DATASET.bin [SEED [XGBOOST_THREADS [SPLITS]]]
// Splits the data 80/20 with a seeded shuffle, trains each variant on the 80 % and prints a Markdown
// table of held-out RMSE, R², Spearman rank correlation, training seconds (the fastest of 3 runs, which
// must give byte-identical models), prediction microseconds per row (single thread, batches of 300
// rows, the size of one step's candidate set) and model size. With SPLITS > 1 it repeats with seeds
// SEED, SEED+1, ... (a new shuffle and training seed each) and reports the mean ± standard deviation
// over splits, and the RMSE difference to dlib's random_forest on the same split (mean ± standard
// error); timings and sizes come from the first split. XGBOOST_THREADS is XGBoost's nthread for training
// (0, the default, lets XGBoost use every core; dlib always uses its default thread pool).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

#include "explore/error.h"
#include "explore/core/rng.h"
#include "explore/learn/regressor.h"
#include "explore/learn/trainer.h"

namespace {

using explore::BoostConfig;
using explore::FeatureVector;
using explore::ForestConfig;
using explore::Regressor;
using explore::RegressorConfig;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

struct Variant {
  std::string name, params;
  RegressorConfig config;
};

std::vector<Variant> variants() {
  std::vector<Variant> v;
  auto add = [&](const std::string& kind, const std::string& params, auto tweak) {
    RegressorConfig c;
    c.kind = kind;
    tweak(c);
    v.push_back({kind, params, c});
  };
  add("random_forest", "defaults (trees 50, min leaf 5)", [](RegressorConfig&) {});
  add("random_forest", "trees 100", [](RegressorConfig& c) { c.params<ForestConfig>().trees = 100; });
  add("random_forest", "min leaf 20", [](RegressorConfig& c) { c.params<ForestConfig>().min_samples_per_leaf = 20; });
  add("xgboost_forest", "defaults (trees 50, min leaf 5, depth 20)", [](RegressorConfig&) {});
  add("xgboost_forest", "trees 100", [](RegressorConfig& c) { c.params<ForestConfig>().trees = 100; });
  add("xgboost_forest", "min leaf 20", [](RegressorConfig& c) { c.params<ForestConfig>().min_samples_per_leaf = 20; });
  add("xgboost_forest", "depth 8", [](RegressorConfig& c) { c.params<ForestConfig>().max_depth = 8; });
  add("xgboost_boosted", "defaults (100 rounds, eta 0.1, depth 6, subsample 0.8)", [](RegressorConfig&) {});
  add("xgboost_boosted", "100 rounds", [](RegressorConfig& c) { c.params<BoostConfig>().rounds = 100; });
  add("xgboost_boosted", "300 rounds", [](RegressorConfig& c) { c.params<BoostConfig>().rounds = 300; });
  add("xgboost_boosted", "300 rounds, depth 4", [](RegressorConfig& c) {
    c.params<BoostConfig>().rounds = 300;
    c.params<BoostConfig>().max_depth = 4;
  });
  add("xgboost_boosted", "100 rounds, eta 0.05, depth 4", [](RegressorConfig& c) {
    c.params<BoostConfig>().rounds = 100;
    c.params<BoostConfig>().learning_rate = 0.05;
    c.params<BoostConfig>().max_depth = 4;
  });
  return v;
}

std::unique_ptr<Regressor> train(const Variant& v, const std::vector<FeatureVector>& x, const std::vector<float>& y,
                                 std::uint64_t seed, int threads) {
  if (v.config.kind == "random_forest") return explore::train_dlib_forest(x, y, v.config.params<ForestConfig>(), seed);
  return explore::train_xgboost(x, y, v.config, seed, threads);
}

std::vector<double> ranks(const std::vector<double>& v) {
  std::vector<std::size_t> order(v.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::vector<double> r(v.size());
  for (std::size_t i = 0; i < order.size();) {  // average ranks of ties
    std::size_t j = i;
    while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]]) ++j;
    for (std::size_t k = i; k <= j; ++k) r[order[k]] = 0.5 * static_cast<double>(i + j);
    i = j + 1;
  }
  return r;
}

double pearson(const std::vector<double>& a, const std::vector<double>& b) {
  const double n = static_cast<double>(a.size());
  const double ma = std::accumulate(a.begin(), a.end(), 0.0) / n, mb = std::accumulate(b.begin(), b.end(), 0.0) / n;
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0.0;
}

struct Scores {
  double rmse, r2, spearman;
};

Scores score(const std::vector<double>& pred, const std::vector<float>& y) {
  const std::vector<double> yd(y.begin(), y.end());
  const double mean = std::accumulate(yd.begin(), yd.end(), 0.0) / static_cast<double>(yd.size());
  double ss_res = 0, ss_tot = 0;
  for (std::size_t i = 0; i < yd.size(); ++i) {
    ss_res += (pred[i] - yd[i]) * (pred[i] - yd[i]);
    ss_tot += (yd[i] - mean) * (yd[i] - mean);
  }
  return {std::sqrt(ss_res / static_cast<double>(yd.size())), ss_tot > 0 ? 1 - ss_res / ss_tot : 0.0,
          pearson(ranks(pred), ranks(yd))};
}

/// Microseconds per row predicting batches of 300 rows on this thread: the best of 10 windows of at
/// least 50 ms each (the minimum is the least disturbed by other load on the machine).
double predict_us_per_row(const Regressor& r, const std::vector<FeatureVector>& rows) {
  constexpr std::size_t kBatch = 300;
  std::vector<FeatureVector> batch(kBatch);
  for (std::size_t i = 0; i < kBatch; ++i) batch[i] = rows[i % rows.size()];
  std::vector<double> out(kBatch);
  r.predict(batch.data(), kBatch, out.data());  // warm-up
  double best = 1e300;
  for (int window = 0; window < 10; ++window) {
    std::size_t calls = 0;
    const auto t0 = Clock::now();
    double elapsed = 0;
    do {
      r.predict(batch.data(), kBatch, out.data());
      ++calls;
      elapsed = seconds_since(t0);
    } while (elapsed < 0.05);
    best = std::min(best, elapsed * 1e6 / static_cast<double>(calls * kBatch));
  }
  return best;
}

struct Split {
  std::vector<FeatureVector> x_train, x_test;
  std::vector<float> y_train, y_test;
};

/// Seeded Fisher-Yates shuffle, then 80 % train / 20 % test.
Split make_split(const std::vector<explore::DataPoint>& data, std::uint64_t seed) {
  std::vector<std::size_t> order(data.size());
  std::iota(order.begin(), order.end(), 0);
  explore::Rng rng(explore::derive_seed(seed, "bench_regressors_split"));
  for (std::size_t i = order.size() - 1; i > 0; --i) std::swap(order[i], order[rng.index(i + 1)]);
  const std::size_t n_train = data.size() * 8 / 10;
  Split s;
  for (std::size_t i = 0; i < order.size(); ++i) {
    const auto& p = data[order[i]];
    (i < n_train ? s.x_train : s.x_test).push_back(p.features);
    (i < n_train ? s.y_train : s.y_test).push_back(p.q);
  }
  return s;
}

struct MeanSd {
  double mean, sd;
};
MeanSd mean_sd(const std::vector<double>& v) {
  const double n = static_cast<double>(v.size());
  const double m = std::accumulate(v.begin(), v.end(), 0.0) / n;
  double ss = 0;
  for (double x : v) ss += (x - m) * (x - m);
  return {m, v.size() > 1 ? std::sqrt(ss / (n - 1)) : 0.0};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 5) {
    std::fprintf(stderr, "usage: %s DATASET.bin [SEED [XGBOOST_THREADS [SPLITS]]]\n", argv[0]);
    return 2;
  }
  try {
    const std::uint64_t seed = argc >= 3 ? std::strtoull(argv[2], nullptr, 10) : 1;
    const int threads = argc >= 4 ? std::atoi(argv[3]) : 0;
    const int n_splits = argc >= 5 ? std::max(1, std::atoi(argv[4])) : 1;
    const std::vector<explore::DataPoint> data = explore::load_dataset(argv[1]);
    if (data.size() < 10) throw explore::InputError(std::string(argv[1]) + ": fewer than 10 data points");
    std::vector<Split> splits;
    for (int k = 0; k < n_splits; ++k) splits.push_back(make_split(data, seed + static_cast<std::uint64_t>(k)));

    std::printf(
        "Data set `%s`: %zu points, %zu train / %zu test; %d split(s), seeds %llu..%llu (split and "
        "training); XGBoost nthread %d%s.\n\n",
        argv[1], data.size(), splits[0].x_train.size(), splits[0].x_test.size(), n_splits,
        static_cast<unsigned long long>(seed), static_cast<unsigned long long>(seed + n_splits - 1), threads,
        threads == 0 ? " (all cores)" : "");
    std::printf(
        "| regressor | parameters | RMSE | R² | Spearman | ΔRMSE vs random_forest defaults | train s | "
        "predict µs/row | model KiB |\n");
    std::printf("|---|---|---:|---:|---:|---:|---:|---:|---:|\n");
    {
      std::vector<double> rmse, r2;
      for (const Split& sp : splits) {
        const double mean =
            std::accumulate(sp.y_train.begin(), sp.y_train.end(), 0.0) / static_cast<double>(sp.y_train.size());
        const Scores s = score(std::vector<double>(sp.y_test.size(), mean), sp.y_test);
        rmse.push_back(s.rmse);
        r2.push_back(s.r2);
      }
      std::printf("| (train mean) | constant | %.4f | %.3f | – | – | – | – | – |\n", mean_sd(rmse).mean,
                  mean_sd(r2).mean);
    }
    std::vector<double> reference_rmse;  // random_forest defaults, per split (the first variant)
    for (const Variant& v : variants()) {
      std::vector<double> rmse, r2, rho;
      double train_s = 1e300, us = 0, kib = 0;
      for (std::size_t k = 0; k < splits.size(); ++k) {
        const Split& sp = splits[k];
        const std::uint64_t train_seed = seed + k;
        // On the first split: 3 runs, the fastest timed, which must give byte-identical models.
        std::unique_ptr<Regressor> model;
        std::string bytes;
        for (int run = 0; run < (k == 0 ? 3 : 1); ++run) {
          const auto t0 = Clock::now();
          std::unique_ptr<Regressor> m = train(v, sp.x_train, sp.y_train, train_seed, threads);
          if (k == 0) train_s = std::min(train_s, seconds_since(t0));
          std::string b = m->serialize();
          if (run > 0 && b != bytes)
            std::fprintf(stderr, "warning: %s %s: run %d gave another model\n", v.name.c_str(), v.params.c_str(),
                         run + 1);
          model = std::move(m);
          bytes = std::move(b);
        }
        std::vector<double> pred(sp.x_test.size());
        model->predict(sp.x_test.data(), sp.x_test.size(), pred.data());
        const Scores s = score(pred, sp.y_test);
        rmse.push_back(s.rmse);
        r2.push_back(s.r2);
        rho.push_back(s.spearman);
        if (k == 0) {
          us = predict_us_per_row(*model, sp.x_test);
          kib = static_cast<double>(bytes.size()) / 1024.0;
        }
      }
      if (reference_rmse.empty()) reference_rmse = rmse;
      std::vector<double> delta(rmse.size());
      for (std::size_t k = 0; k < rmse.size(); ++k) delta[k] = rmse[k] - reference_rmse[k];
      const MeanSd m_rmse = mean_sd(rmse), m_r2 = mean_sd(r2), m_delta = mean_sd(delta);
      // ± is the standard deviation over splits for RMSE and R², the standard error of the paired mean for Δ.
      std::printf("| %s | %s | %.4f ± %.4f | %.3f ± %.3f | %.3f | %+.4f ± %.4f | %.2f | %.2f | %.0f |\n",
                  v.name.c_str(), v.params.c_str(), m_rmse.mean, m_rmse.sd, m_r2.mean, m_r2.sd, mean_sd(rho).mean,
                  m_delta.mean, m_delta.sd / std::sqrt(static_cast<double>(delta.size())), train_s, us, kib);
      std::fflush(stdout);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
