// The XGBoost regressors (learn/xgboost_regressor.cpp): save/load round trips, determinism across
// XGBoost thread counts, thread-safe prediction and clean errors for unreadable payloads.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "explore/core/checked_file.h"
#include "explore/error.h"
#include "explore/core/rng.h"
#include "explore/learn/q_model.h"
#include "explore/learn/regressor.h"
#include "test_util.h"

namespace {

using explore::BoostConfig;
using explore::FeatureVector;
using explore::ForestConfig;
using explore::kFeatureCount;

struct Data {
  std::vector<FeatureVector> x;
  std::vector<float> y;
};

// A smooth nonlinear target of a few features plus noise: enough structure for several levels of splits.
Data make_data(std::size_t n, std::uint64_t seed) {
  explore::Rng rng(seed);
  Data d;
  for (std::size_t i = 0; i < n; ++i) {
    FeatureVector f;
    for (int j = 0; j < kFeatureCount; ++j) f[j] = static_cast<float>(rng.uniform());
    const double q = 0.3 * f[0] + 0.2 * std::sin(6.0 * f[1]) * f[2] + 0.1 * (f[3] > 0.5 ? 1 : 0) * f[4] +
                     0.02 * (rng.uniform() - 0.5);
    d.x.push_back(f);
    d.y.push_back(static_cast<float>(q));
  }
  return d;
}

explore::RegressorConfig config(const std::string& kind) {
  explore::RegressorConfig c;
  c.kind = kind;
  c.params<ForestConfig>().trees = 20;
  c.params<BoostConfig>().rounds = 40;
  return c;
}

std::vector<double> predict_all(const explore::Regressor& r, const std::vector<FeatureVector>& x) {
  std::vector<double> out(x.size());
  r.predict(x.data(), x.size(), out.data());
  return out;
}

class XGBoostKinds : public ::testing::TestWithParam<std::string> {};

TEST_P(XGBoostKinds, LearnsTheTarget) {
  const Data train = make_data(4000, 1), test = make_data(1000, 2);
  const explore::QModel m = explore::QModel::train(train.x, train.y, config(GetParam()), 7);
  EXPECT_EQ(m.kind(), GetParam());
  const std::vector<double> p = m.predict(test.x);
  double mean = 0;
  for (float v : test.y) mean += v;
  mean /= static_cast<double>(test.y.size());
  double ss_res = 0, ss_tot = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    ss_res += (p[i] - test.y[i]) * (p[i] - test.y[i]);
    ss_tot += (test.y[i] - mean) * (test.y[i] - mean);
  }
  EXPECT_GT(1 - ss_res / ss_tot, 0.8);
}

TEST_P(XGBoostKinds, SaveLoadRoundTripGivesIdenticalPredictions) {
  explore_test::TempDir dir("xgboost_roundtrip");
  const Data train = make_data(3000, 3), test = make_data(500, 4);
  const explore::QModel m = explore::QModel::train(train.x, train.y, config(GetParam()), 11);
  m.save(dir.file("model.bin"));
  const explore::QModel loaded = explore::QModel::load(dir.file("model.bin"));
  EXPECT_EQ(loaded.kind(), GetParam());
  const std::vector<double> a = m.predict(test.x), b = loaded.predict(test.x);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << "row " << i;
  EXPECT_EQ(m.predict(test.x[0]), a[0]);  // a single row predicts as in a batch
  // Saving the loaded model gives the same bytes.
  loaded.save(dir.file("again.bin"));
  EXPECT_EQ(explore_test::read_text(dir.file("model.bin")), explore_test::read_text(dir.file("again.bin")));
}

TEST_P(XGBoostKinds, SameModelWithOneOrTwoThreads) {
  const Data train = make_data(6000, 5), test = make_data(500, 6);
  const explore::RegressorConfig c = config(GetParam());
  const auto one = explore::train_xgboost(train.x, train.y, c, 42, 1);
  const auto two = explore::train_xgboost(train.x, train.y, c, 42, 2);
  const auto dflt = explore::train_xgboost(train.x, train.y, c, 42, 0);
  EXPECT_TRUE(one->serialize() == two->serialize()) << "saved models differ between nthread 1 and 2";
  EXPECT_TRUE(one->serialize() == dflt->serialize()) << "saved models differ between nthread 1 and default";
  EXPECT_EQ(predict_all(*one, test.x), predict_all(*two, test.x));
  // The seed matters (row and column sampling).
  const auto other = explore::train_xgboost(train.x, train.y, c, 43, 1);
  EXPECT_FALSE(one->serialize() == other->serialize());
}

TEST_P(XGBoostKinds, ConcurrentPredictionMatchesSerial) {
  const Data train = make_data(2000, 7), test = make_data(1200, 8);
  const auto model = explore::train_xgboost(train.x, train.y, config(GetParam()), 3);
  const std::vector<double> serial = predict_all(*model, test.x);
  constexpr int kThreads = 4, kRows = 300;
  std::vector<std::vector<double>> got(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      std::vector<double> out(kRows);
      for (int rep = 0; rep < 50; ++rep) {
        model->predict(test.x.data() + t * kRows, kRows, out.data());
        if (rep == 0)
          got[t] = out;
        else if (out != got[t])
          got[t].clear();
      }
    });
  for (auto& th : threads) th.join();
  for (int t = 0; t < kThreads; ++t) {
    ASSERT_EQ(got[t].size(), static_cast<std::size_t>(kRows)) << "thread " << t;
    for (int i = 0; i < kRows; ++i) ASSERT_EQ(got[t][i], serial[t * kRows + i]);
  }
}

INSTANTIATE_TEST_SUITE_P(Kinds, XGBoostKinds, ::testing::Values("xgboost_forest", "xgboost_boosted"));

// Ranking data like ExpLOre's: per state, a large state-only offset (what Q mostly tracks) plus a small
// action-dependent part of a few features. Labels sit on a grid of 1/64 and offsets are whole numbers,
// so every label difference is exact in float.
struct Ranked {
  std::vector<FeatureVector> x;
  std::vector<float> y;
  explore::StateGroups groups;
};

Ranked make_ranked(int states, int actions, std::uint64_t seed, bool shift) {
  explore::Rng rng(seed);
  Ranked d;
  for (int s = 0; s < states; ++s) {
    const double drawn = static_cast<double>(rng.integer(-8, 8));  // drawn either way: the same features
    const double offset = shift ? drawn : 0.0;
    for (int a = 0; a < actions; ++a) {
      FeatureVector f;
      for (int j = 0; j < kFeatureCount; ++j) f[j] = static_cast<float>(rng.uniform());
      const double part = 0.5 * f[0] + 0.25 * (f[1] > 0.5 ? f[2] : 0.0);
      d.x.push_back(f);
      d.y.push_back(static_cast<float>(offset + std::round(part * 64.0) / 64.0));
    }
    d.groups.push_back(static_cast<std::uint32_t>(actions));
  }
  return d;
}

explore::RegressorConfig pairwise_config() {
  explore::RegressorConfig c = config("xgboost_boosted");
  c.params<BoostConfig>().objective = "pairwise";
  return c;
}

/// The share of ordered pairs within a state that the scores order as the labels do.
double pair_accuracy(const std::vector<double>& score, const Ranked& d) {
  std::size_t right = 0, all = 0, begin = 0;
  for (const std::uint32_t size : d.groups) {
    for (std::size_t i = begin; i < begin + size; ++i)
      for (std::size_t j = begin; j < begin + size; ++j)
        if (d.y[i] > d.y[j]) ++all, right += score[i] > score[j];
    begin += size;
  }
  return static_cast<double>(right) / static_cast<double>(all);
}

TEST(XGBoostPairwise, OrdersTheActionsOfUnseenStates) {
  const Ranked train = make_ranked(300, 20, 1, true), test = make_ranked(100, 20, 2, true);
  const auto model = explore::train_xgboost(train.x, train.y, pairwise_config(), 5, 1, train.groups);
  EXPECT_GT(pair_accuracy(predict_all(*model, test.x), test), 0.9);
}

TEST(XGBoostPairwise, FitsOnlyTheOrderWithinEachState) {
  // Shifting every state's labels by a whole number changes no comparison: the same model, byte for byte.
  const Ranked plain = make_ranked(200, 15, 3, false), shifted = make_ranked(200, 15, 3, true);
  ASSERT_EQ(plain.x, shifted.x);
  const auto a = explore::train_xgboost(plain.x, plain.y, pairwise_config(), 7, 1, plain.groups);
  const auto b = explore::train_xgboost(shifted.x, shifted.y, pairwise_config(), 7, 1, shifted.groups);
  EXPECT_TRUE(a->serialize() == b->serialize());
  // A squared-error fit of the same rows does see the shift.
  const auto c = explore::train_xgboost(plain.x, plain.y, config("xgboost_boosted"), 7, 1);
  const auto d = explore::train_xgboost(shifted.x, shifted.y, config("xgboost_boosted"), 7, 1);
  EXPECT_FALSE(c->serialize() == d->serialize());
}

TEST(XGBoostPairwise, SameModelWithOneOrTwoThreadsAndNeedsTheStates) {
  const Ranked train = make_ranked(150, 20, 4, true);
  const auto one = explore::train_xgboost(train.x, train.y, pairwise_config(), 9, 1, train.groups);
  const auto two = explore::train_xgboost(train.x, train.y, pairwise_config(), 9, 2, train.groups);
  EXPECT_TRUE(one->serialize() == two->serialize());
  EXPECT_THROW(explore::train_xgboost(train.x, train.y, pairwise_config(), 9, 1), std::logic_error);
  explore::StateGroups short_groups(train.groups.begin(), train.groups.end() - 1);
  EXPECT_THROW(explore::train_xgboost(train.x, train.y, pairwise_config(), 9, 1, short_groups), std::logic_error);
}

TEST(XGBoostPairwise, ConfigurationErrorsNameTheKey) {
  explore::RegressorConfig c = pairwise_config();
  c.kind = "xgboost_forest";
  EXPECT_THROW(explore::validate(c, "train."), explore::InputError);
  c = pairwise_config();
  c.params<BoostConfig>().objective = "listwise";
  try {
    explore::validate(c, "train.");
    ADD_FAILURE() << "unknown objective accepted";
  } catch (const explore::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("train.boost.objective"), std::string::npos) << e.what();
  }
  c = pairwise_config();
  c.params<BoostConfig>().pairs_per_row = 0;
  EXPECT_THROW(explore::validate(c, "train."), explore::InputError);
}

void expect_input_error(const std::string& bytes, const std::string& what) {
  try {
    explore::load_xgboost(bytes, "model.bin");
    ADD_FAILURE() << what << ": loaded";
  } catch (const explore::InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("model.bin: ", 0), 0u) << what << ": " << e.what();
  }
}

TEST(XGBoostLoad, BadPayloadsAreInputErrors) {
  expect_input_error("", "empty");
  expect_input_error("x", "one byte");
  expect_input_error("not a model at all", "text");
  expect_input_error(std::string(64, '\0'), "zeros");
  expect_input_error("{", "lone brace");
  expect_input_error("{\"learner\": 3}", "wrong JSON");
  expect_input_error(std::string("{") + std::string(200, '\xff'), "brace then junk");
  const Data train = make_data(500, 9);
  const std::string good = explore::train_xgboost(train.x, train.y, config("xgboost_boosted"), 1)->serialize();
  for (std::size_t cut : {good.size() / 2, good.size() - 1, std::size_t{10}})
    expect_input_error(good.substr(0, cut), "truncated to " + std::to_string(cut));
  EXPECT_NO_THROW(explore::load_xgboost(good, "model.bin"));
}

TEST(XGBoostLoad, QModelNamesTheFileForABadXGBoostPayload) {
  explore_test::TempDir dir("xgboost_bad");
  const std::string path = dir.file("model.bin");
  explore::write_checked_file(path, "model", explore::QModel::kFormatVersion,
                              explore::QModel::payload_header("xgboost_forest") + "{garbage");
  try {
    explore::QModel::load(path);
    ADD_FAILURE() << "loaded";
  } catch (const explore::InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("xgboost"), std::string::npos)
        << e.what() << ": the payload itself is refused";
  }
}

}  // namespace
