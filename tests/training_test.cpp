// ExpLOre training: β schedule, Q labels, aggregation, learned-policy feasibility, model files, resume
// and determinism.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <thread>

#include "explore/core/checked_file.h"
#include "explore/error.h"
#include "explore/experiment/config_tree.h"
#include "explore/experiment/experiment.h"
#include "explore/experiment/instances.h"
#include "explore/learn/learned_policy.h"
#include "explore/learn/trainer.h"
#include "explore/policy/oracle_policy.h"
#include "explore/policy/policy.h"
#include "explore/experiment/standard_policies.h"
#include "test_util.h"

namespace explore {
namespace {

using explore_test::read_text;
using explore_test::TempDir;
using explore_test::write_text;

/// A small training problem: runs in a fraction of a second per iteration.
const char* kTrainConfig = R"(seed: 5
budget: 150
horizon: 8
nodes: 40
world:
  generator: block_world
  width: 60
  height: 60
sensor:
  range: 20
  rays: 32
train:
  iterations: 3
  points_per_iteration: 12
  worlds: 2
  node_sets: 3
  validation_worlds: 1
  validation_node_sets: 2
  query_all_actions: false
  label: q
  forest:
    trees: 8
)";

struct TrainSetup {
  ExperimentConfig experiment;
  TrainConfig train;
  std::string resolved;
};

TrainSetup make_setup(const std::vector<std::string>& sets = {}) {
  ConfigTree tree = ConfigTree::from_string(kTrainConfig, "test");
  for (const auto& s : sets) tree.apply_override(s);
  TrainSetup s;
  s.experiment = read_experiment(tree, explore::standard_policies());
  s.train = read_train_config(tree);
  tree.check_unknown_keys();
  s.resolved = tree.resolved().dump();
  return s;
}

TEST(Training, BetaScheduleIsGeometric) {
  TrainConfig t;
  t.alpha = 0.3;
  EXPECT_DOUBLE_EQ(mixture_beta(t, 1), 1.0);
  EXPECT_DOUBLE_EQ(mixture_beta(t, 2), 0.7);
  EXPECT_NEAR(mixture_beta(t, 3), 0.49, 1e-12);
  EXPECT_NEAR(mixture_beta(t, 11), std::pow(0.7, 10), 1e-12);
  t.alpha = 1.0;
  EXPECT_DOUBLE_EQ(mixture_beta(t, 2), 0.0);
}

TEST(Training, QLabelEqualsTheRewardOfTheExecutedRollout) {
  const TrainSetup s = make_setup();
  const TrainContext ctx = make_train_context(s.experiment, s.train);
  int checked = 0;
  for (bool replan : {true, false}) {
    OracleConfig oc;
    oc.replan = replan;
    for (std::size_t i = 0; i < ctx.train_instances.size(); ++i) {
      const ProblemInstance& inst = ctx.train_instances[i];
      // Roll in two random steps, then label three feasible actions and execute each.
      Episode ep(inst, s.experiment.episode);
      Rng rng(i);
      for (int k = 0; k < 2; ++k) {
        const auto f = ep.feasible_actions();
        if (f.empty()) break;
        ep.apply(f[rng.index(f.size())]);
      }
      const auto feasible = ep.feasible_actions();
      for (std::size_t j = 0; j < feasible.size() && j < 3; ++j) {
        const int a = feasible[j];
        const double label = oracle_q_label(ep, a, oc);
        Episode replay(inst, s.experiment.episode);
        for (std::size_t k = 1; k < ep.path.size(); ++k) replay.apply(ep.path[k]);
        double executed = replay.apply(a);
        OraclePolicy oracle(replan);
        Rng unused(0);
        while (replay.step < s.experiment.episode.horizon) {
          const auto f = replay.feasible_actions();
          if (f.empty()) break;
          executed += replay.apply(oracle.select(replay, f, unused));
        }
        EXPECT_NEAR(label, executed, 1e-9) << "instance " << i << " action " << a << " replan " << replan;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 10);
}

TEST(Training, LearnerRolloutLabelEqualsTheReturnOfTheRolloutThatProducedIt) {
  // train.rollout: learner labels an action with policy_q_label: what the learner's own roll-out from
  // s ∪ a gathers. Checked against an episode run independently to the end: its final cumulative
  // reward minus what the state had gathered, for a seeded policy (random) and a deterministic one.
  const TrainSetup s = make_setup();
  const TrainContext ctx = make_train_context(s.experiment, s.train);
  int checked = 0;
  for (const char* name : {"random", "average_entropy"}) {
    for (std::size_t i = 0; i < ctx.train_instances.size() && i < 6; ++i) {
      const ProblemInstance& inst = ctx.train_instances[i];
      Episode ep(inst, s.experiment.episode);
      Rng rng(i + 40);
      double gathered = 0;
      for (int k = 0; k < 2; ++k) {
        const auto f = ep.feasible_actions();
        if (f.empty()) break;
        gathered += ep.apply(f[rng.index(f.size())]);
      }
      const auto feasible = ep.feasible_actions();
      for (std::size_t j = 0; j < feasible.size() && j < 3; ++j) {
        const int a = feasible[j];
        const std::uint64_t seed = 1000 + i * 10 + j;
        auto labeller = explore::standard_policies()->make(name, {});
        const double label = policy_q_label(ep, a, *labeller, seed);
        // The same episode, driven to its end by a fresh policy with the same seed.
        Episode run(inst, s.experiment.episode);
        double total = 0;
        for (std::size_t k = 1; k < ep.path.size(); ++k) total += run.apply(ep.path[k]);
        ASSERT_DOUBLE_EQ(total, gathered);
        total += run.apply(a);
        auto driver = explore::standard_policies()->make(name, {});
        Rng policy_rng(seed);
        while (run.step < s.experiment.episode.horizon) {
          const auto f = run.feasible_actions();
          if (f.empty()) break;
          total += run.apply(driver->select(run, f, policy_rng));
        }
        EXPECT_NEAR(label, total - gathered, 1e-12) << name << " instance " << i << " action " << a;
        EXPECT_GT(label, 0.0);
        ++checked;
      }
    }
  }
  EXPECT_GE(checked, 20);
}

TEST(Training, AggregationGrowsTheDataSetAndEveryModelIsKept) {
  const TrainSetup s = make_setup();
  const TrainContext ctx = make_train_context(s.experiment, s.train);
  TempDir dir("train_agg");
  const auto records = run_training(ctx, dir.path().string(), s.resolved, false, {});
  ASSERT_EQ(records.size(), 3u);
  for (std::size_t i = 0; i < records.size(); ++i) {
    EXPECT_EQ(records[i].data_points, (i + 1) * 12) << "iteration " << i + 1;
    EXPECT_TRUE(std::filesystem::exists(dir.file("models/iter_00" + std::to_string(i + 1) + ".model")));
  }
  EXPECT_EQ(load_dataset(dir.file("dataset.bin")).size(), 36u);
  EXPECT_TRUE(std::filesystem::exists(dir.file("model.bin")));
  const auto j = nlohmann::json::parse(read_text(dir.file("training.json")));
  EXPECT_EQ(j["iterations"].size(), 3u);
  EXPECT_EQ(j["iterations_done"], 3);
}

TEST(Training, LearnedPolicyOnlyPicksFeasibleActions) {
  const TrainSetup s = make_setup();
  const TrainContext ctx = make_train_context(s.experiment, s.train);
  TempDir dir("train_feasible");
  run_training(ctx, dir.path().string(), s.resolved, false, {});
  auto model = QModel::load_shared(dir.file("model.bin"));
  for (double budget : {20.0, 60.0, 150.0}) {
    EpisodeConfig cfg = s.experiment.episode;
    cfg.budget = budget;
    for (const auto& inst : ctx.train_instances) {
      LearnedPolicy policy(model, "learned");
      // run_episode throws if a policy picks an action outside A_feas.
      const auto r = run_episode(inst, policy, cfg, 1);
      EXPECT_LE(r.cumulative_cost.back(), budget + 1e-9);
      std::vector<int> sorted = r.path;
      std::sort(sorted.begin(), sorted.end());
      EXPECT_EQ(std::unique(sorted.begin(), sorted.end()), sorted.end());
    }
  }
}

TEST(Training, ModelRoundTripGivesIdenticalPredictions) {
  std::vector<FeatureVector> x;
  std::vector<float> y;
  Rng rng(3);
  for (int i = 0; i < 300; ++i) {
    FeatureVector f;
    for (auto& v : f) v = static_cast<float>(rng.uniform());
    x.push_back(f);
    y.push_back(f[0] * 2 - f[3] + static_cast<float>(rng.uniform(0, 0.1)));
  }
  for (const std::string kind : {"random_forest", "xgboost_boosted", "xgboost_forest"}) {
    RegressorConfig rc;
    rc.kind = kind;
    rc.params<ForestConfig>().trees = 10;
    const QModel m = QModel::train(x, y, rc, 9);
    TempDir dir("model_rt");
    m.save(dir.file("m.model"));
    const QModel back = QModel::load(dir.file("m.model"));
    EXPECT_EQ(back.kind(), kind);
    ASSERT_EQ(m.predict(x), back.predict(x)) << kind;
    // The model learned something: predictions follow the target's main terms.
    EXPECT_GT(m.predict(FeatureVector{1, 0, 0, 0}), m.predict(FeatureVector{0, 0, 0, 1})) << kind;
  }
}

TEST(Training, ASharedModelRewrittenOnDiskIsLoadedAgain) {
  std::vector<FeatureVector> x;
  std::vector<float> a, b;
  Rng rng(4);
  for (int i = 0; i < 200; ++i) {
    FeatureVector f;
    for (auto& v : f) v = static_cast<float>(rng.uniform());
    x.push_back(f);
    a.push_back(f[0]);
    b.push_back(-f[0]);  // the opposite preference
  }
  RegressorConfig rc;
  rc.kind = "xgboost_boosted";
  TempDir dir("model_reload");
  const std::string path = dir.file("m.model");
  QModel::train(x, a, rc, 1).save(path);
  const auto first = QModel::load_shared(path);
  EXPECT_EQ(QModel::load_shared(path), first) << "an unchanged file is served from the cache";
  const FeatureVector hi{1, 0, 0, 0}, lo{0, 0, 0, 0};
  ASSERT_GT(first->predict(hi), first->predict(lo));
  // Rewritten in place (another size or time stamp): the next load serves the new model.
  QModel::train(x, b, rc, 2).save(path);
  std::filesystem::last_write_time(path, std::filesystem::last_write_time(path) + std::chrono::seconds(2));
  const auto second = QModel::load_shared(path);
  EXPECT_NE(second, first);
  EXPECT_LT(second->predict(hi), second->predict(lo));
  EXPECT_GT(first->predict(hi), first->predict(lo)) << "a policy holding the old model keeps it";
}

class BadModelFile : public ::testing::Test {
 protected:
  void SetUp() override {
    std::vector<FeatureVector> x(40);
    std::vector<float> y(40);
    for (int i = 0; i < 40; ++i) x[i][0] = static_cast<float>(i), y[i] = static_cast<float>(i % 7);
    RegressorConfig rc;
    rc.params<ForestConfig>().trees = 3;
    QModel::train(x, y, rc, 1).save(dir_.file("good.model"));
    good_ = read_text(dir_.file("good.model"));
  }
  std::string expect_error(const std::string& bytes) {
    write_text(dir_.file("bad.model"), bytes);
    try {
      QModel::load(dir_.file("bad.model"));
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("bad.model"), std::string::npos) << "error must name the file";
      return e.what();
    }
    ADD_FAILURE() << "no InputError";
    return "";
  }
  TempDir dir_{"bad_model"};
  std::string good_;
};

TEST_F(BadModelFile, Missing) { EXPECT_THROW(QModel::load(dir_.file("nope.model")), InputError); }
TEST_F(BadModelFile, NotAModel) {
  EXPECT_NE(expect_error("hello world, not a model").find("not an explore"), std::string::npos);
}
TEST_F(BadModelFile, Truncated) {
  EXPECT_NE(expect_error(good_.substr(0, good_.size() / 2)).find("truncated"), std::string::npos);
  EXPECT_NE(expect_error(good_.substr(0, 12)).find("truncated"), std::string::npos);
}
TEST_F(BadModelFile, Corrupted) {
  std::string bad = good_;
  bad[bad.size() - 5] ^= 0x5A;
  EXPECT_NE(expect_error(bad).find("checksum"), std::string::npos);
}
TEST_F(BadModelFile, OtherVersion) {
  // Version field: after magic (8 bytes), kind length (4) and kind ("model", 5 bytes).
  std::string bad = good_;
  bad[8 + 4 + 5] = static_cast<char>(QModel::kFormatVersion + 1);
  EXPECT_NE(expect_error(bad).find("format version"), std::string::npos);
}
TEST_F(BadModelFile, RecordsItsFeatureNamesAndRefusesOthers) {
  // The payload after the kind: the feature count and each name with its seen flag, in this build's order.
  const std::string payload = read_checked_file(dir_.file("good.model"), "model", QModel::kFormatVersion);
  std::uint32_t kind_len = 0, count = 0;
  std::memcpy(&kind_len, payload.data(), 4);
  std::size_t at = 4 + kind_len;
  std::memcpy(&count, payload.data() + at, 4);
  ASSERT_EQ(count, static_cast<std::uint32_t>(kFeatureCount));
  at += 4;
  std::vector<std::string> names;
  std::string flags;
  for (std::uint32_t i = 0; i < count; ++i) {
    std::uint32_t len = 0;
    std::memcpy(&len, payload.data() + at, 4);
    names.push_back(payload.substr(at + 4, len));
    flags += payload[at + 4 + len];
    at += 5 + len;
  }
  for (int i = 0; i < kFeatureCount; ++i) EXPECT_EQ(names[i], feature_name(i));
  for (char f : flags) EXPECT_EQ(f, 1) << "good_ was trained on every feature";
  const std::string library = payload.substr(at), kind = payload.substr(4, kind_len);
  auto u32 = [](std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
  auto v4_payload = [&](const std::vector<std::string>& list, char flag) {
    std::string p = u32(kind_len) + kind + u32(static_cast<std::uint32_t>(list.size()));
    for (const auto& n : list) p += u32(static_cast<std::uint32_t>(n.size())) + n + flag;
    return p + library;
  };
  // Two features in another order: refused, naming the first difference.
  std::vector<std::string> swapped = names;
  std::swap(swapped[6], swapped[7]);
  write_checked_file(dir_.file("bad.model"), "model", QModel::kFormatVersion, v4_payload(swapped, 1));
  try {
    QModel::load(dir_.file("bad.model"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("feature 6 is 'distance_rel_budget' in the model and 'distance_rel_max' here"),
              std::string::npos)
        << e.what();
  }
  write_checked_file(dir_.file("flag.model"), "model", QModel::kFormatVersion, v4_payload(names, 7));
  EXPECT_NE(expect_error(read_text(dir_.file("flag.model"))).find("flag of 'ig_average_entropy'"), std::string::npos);
  // Files of the builds with 16 features (version 2 without names, version 3 with them) are refused
  // with the count and the first feature they lack, not misread.
  for (std::uint32_t version : {2u, 3u}) {
    std::string p = u32(kind_len) + kind + u32(16);
    if (version == 3)
      for (int i = 0; i < 16; ++i) p += u32(static_cast<std::uint32_t>(names[i].size())) + names[i];
    write_checked_file(dir_.file("old.model"), "model", version, p + library);
    try {
      QModel::load(dir_.file("old.model"));
      FAIL() << "version " << version << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("trained on 16 features"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("feature 16 is none in the model and 'unknown_visible_frac' here"),
                std::string::npos)
          << e.what();
    }
  }
}
/// `n` rows of features drawn uniformly in [0, 1) from `seed`, each labelled label(row).
template <class Label>
void uniform_rows(std::uint64_t seed, int n, Label label, std::vector<FeatureVector>& x, std::vector<float>& y) {
  Rng rng(seed);
  for (int i = 0; i < n; ++i) {
    FeatureVector f{};
    for (auto& v : f) v = static_cast<float>(rng.uniform());
    x.push_back(f);
    y.push_back(label(f));
  }
}

TEST(FeatureMask, ReadByNameSavedWithTheModelAndHeldAtZero) {
  EXPECT_EQ(FeatureMask::legacy16().names().size(), 16u);
  EXPECT_EQ(FeatureMask::all().names().size(), static_cast<std::size_t>(kFeatureCount));
  try {
    FeatureMask::from_names({"time", "option_value"}, "cfg.yaml: key 'train.features'");
    FAIL() << "unknown feature accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(
        std::string(e.what()).rfind("cfg.yaml: key 'train.features': unknown feature 'option_value' (known: ig_", 0),
        0u)
        << e.what();
  }
  // A model trained without feature 17 predicts the same whatever that feature's value.
  std::vector<FeatureVector> x;
  std::vector<float> y;
  uniform_rows(
      4, 400, [](const FeatureVector& f) { return f[17] + 0.5f * f[0]; }, x, y);
  FeatureMask mask = FeatureMask::all();
  mask.on[17] = false;
  RegressorConfig config;
  config.params<BoostConfig>().rounds = 20;
  const QModel m = QModel::train(x, y, config, 3, 1, mask);
  TempDir dir("feature_mask");
  m.save(dir.file("m.model"));
  const QModel back = QModel::load(dir.file("m.model"));
  EXPECT_TRUE(back.features() == mask);
  FeatureVector a = x[0], b = x[0];
  a[17] = 0.0f, b[17] = 1.0f;
  EXPECT_EQ(back.predict(a), back.predict(b));
  a[0] = 0.0f, b[0] = 1.0f;
  EXPECT_NE(back.predict(a), back.predict(b)) << "feature 0 is seen";
  EXPECT_EQ(back.predict(x), m.predict(x));
}
TEST(FeatureMask, AModelOfTheEarlierFeaturesReadsTheirInputsOnlyAndIsWrittenAsTheEarlierBuildsWroteIt) {
  // A model that sees none of the route and frontier features (features 20-23) is trained on the first
  // kFeatureCountBeforeRoutes inputs, its file lists those names only (the layout of the earlier builds, so
  // the shipped models load), and what the later features hold never changes its predictions; a model
  // that sees one of them has every input. Both regressor libraries.
  ASSERT_EQ(explore::feature_width(FeatureMask::legacy16()), explore::kFeatureCountBeforeRoutes);
  ASSERT_EQ(explore::feature_width(FeatureMask::all()), kFeatureCount);
  std::vector<FeatureVector> x;
  std::vector<float> y;
  uniform_rows(
      6, 300, [](const FeatureVector& f) { return f[2] + f[kFeatureCount - 1]; }, x, y);
  FeatureMask earlier = FeatureMask::all(), later = FeatureMask::all();
  for (int i = explore::kFeatureCountBeforeRoutes; i < kFeatureCount; ++i)
    earlier.on[static_cast<std::size_t>(i)] = false;
  for (const char* kind : {"xgboost_boosted", "random_forest"}) {
    RegressorConfig config;
    config.kind = kind;
    config.params<BoostConfig>().rounds = 10;
    config.params<explore::ForestConfig>().trees = 5;
    TempDir dir("feature_width");
    for (const FeatureMask& mask : {earlier, later}) {
      const QModel m = QModel::train(x, y, config, 3, 1, mask);
      m.save(dir.file("m.model"));
      const std::string payload = read_checked_file(dir.file("m.model"), "model", QModel::kFormatVersion);
      std::uint32_t kind_len = 0, count = 0;
      std::memcpy(&kind_len, payload.data(), 4);
      std::memcpy(&count, payload.data() + 4 + kind_len, 4);
      const QModel back = QModel::load(dir.file("m.model"));
      EXPECT_EQ(back.predict(x), m.predict(x)) << kind;
      FeatureVector a = x[0], b = x[0];
      b[kFeatureCount - 1] = a[kFeatureCount - 1] > 0.5f ? 0.0f : 1.0f;
      if (mask == earlier) {
        EXPECT_EQ(count, static_cast<std::uint32_t>(explore::kFeatureCountBeforeRoutes)) << kind;
        EXPECT_TRUE(back.features() == mask) << kind;
        EXPECT_EQ(back.predict(a), back.predict(b)) << kind << ": reads a feature it was not given";
      } else {
        EXPECT_EQ(count, static_cast<std::uint32_t>(kFeatureCount)) << kind;
        EXPECT_NE(back.predict(a), back.predict(b)) << kind << ": the last feature is seen";
      }
    }
  }
}
TEST_F(BadModelFile, WrongFeatureCount) {
  std::string payload;
  const std::uint32_t kind_len = 13, features = kFeatureCount - 1;
  payload.append(reinterpret_cast<const char*>(&kind_len), 4);
  payload += "random_forest";
  payload.append(reinterpret_cast<const char*>(&features), 4);
  write_checked_file(dir_.file("bad.model"), "model", 2, payload);  // the version 2 layout
  try {
    QModel::load(dir_.file("bad.model"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("features"), std::string::npos) << e.what();
  }
}
TEST_F(BadModelFile, DatasetIsNotAModel) {
  save_dataset({}, dir_.file("d.bin"));
  EXPECT_NE(expect_error(read_text(dir_.file("d.bin"))).find("expected a 'model'"), std::string::npos);
}

TEST(Training, ResumeGivesTheSameModelAsAnUninterruptedRun) {
  const TrainSetup full = make_setup({"train.iterations=4"});
  const TrainSetup half = make_setup({"train.iterations=2"});
  TempDir a("resume_a"), b("resume_b");
  run_training(make_train_context(full.experiment, full.train), a.path().string(), full.resolved, false, {});
  run_training(make_train_context(half.experiment, half.train), b.path().string(), half.resolved, false, {});
  // Simulate a crash after iteration 2 that left a half-written next iteration behind: a stale temp file.
  write_text(b.file("dataset.bin.tmp"), "garbage");
  run_training(make_train_context(full.experiment, full.train), b.path().string(), full.resolved, true, {});
  EXPECT_EQ(read_text(a.file("model.bin")), read_text(b.file("model.bin")));
  EXPECT_EQ(read_text(a.file("dataset.bin")), read_text(b.file("dataset.bin")));
  EXPECT_EQ(read_text(a.file("models/iter_004.model")), read_text(b.file("models/iter_004.model")));
}

/// A checkpoint damaged on disk (one flipped byte, a truncated file, a damaged model) is detected by
/// its checksum; the resume keeps the iterations before it, redoes the rest and ends with the same files.
TEST(Training, DamagedCheckpointsAreDetectedAndTheRunResumesFromTheLastGoodOne) {
  const TrainSetup s = make_setup({"train.iterations=4"});
  TempDir ref("damaged_ref");
  run_training(make_train_context(s.experiment, s.train), ref.path().string(), s.resolved, false, {});
  const auto checkpoint = load_iteration_checkpoint(ref.file("data/iter_002.bin"));
  EXPECT_EQ(checkpoint.record.iteration, 2);
  EXPECT_FALSE(checkpoint.data.empty());

  struct Damage {
    const char* file;
    bool truncate;
  };
  for (const Damage d : {Damage{"data/iter_003.bin", false}, Damage{"data/iter_002.bin", true},
                         Damage{"models/iter_003.model", false}, Damage{"training.json", true}}) {
    SCOPED_TRACE(std::string(d.file) + (d.truncate ? " truncated" : " with a flipped byte"));
    TempDir run("damaged_run");
    // A copy of the finished reference run: training is deterministic, so it is the run this
    // directory would hold after training it again (four trainings fewer: the slowest test under ASan).
    std::filesystem::copy(ref.path(), run.path(),
                          std::filesystem::copy_options::recursive | std::filesystem::copy_options::overwrite_existing);
    std::string bytes = read_text(run.file(d.file));
    if (d.truncate) {
      bytes.resize(bytes.size() / 2);
    } else {
      bytes[bytes.size() * 2 / 3] ^= 0x10;
    }
    write_text(run.file(d.file), bytes);
    if (std::string(d.file).rfind("data/", 0) == 0) {
      EXPECT_THROW(load_iteration_checkpoint(run.file(d.file)), InputError);
    }
    // model.bin also stale: the damaged iteration might have been the best.
    write_text(run.file("model.bin"), "stale");
    std::vector<int> redone;
    run_training(make_train_context(s.experiment, s.train), run.path().string(), s.resolved, true,
                 [&](const IterationRecord& r) { redone.push_back(r.iteration); });
    if (std::string(d.file) == "training.json") {
      EXPECT_TRUE(redone.empty()) << "the summary is not needed to resume";
    } else {
      ASSERT_FALSE(redone.empty());
      EXPECT_EQ(redone.front(), std::string(d.file).find("002") != std::string::npos ? 2 : 3);
    }
    EXPECT_EQ(read_text(ref.file("model.bin")), read_text(run.file("model.bin")));
    EXPECT_EQ(read_text(ref.file("dataset.bin")), read_text(run.file("dataset.bin")));
    EXPECT_EQ(nlohmann::json::parse(read_text(run.file("training.json")))["iterations_done"], 4);
  }
}

TEST(Training, SameDataAndModelWithOneAndTwoThreads) {
  const TrainSetup one = make_setup({"threads=1"});
  const TrainSetup two = make_setup({"threads=2"});
  TempDir a("threads_1"), b("threads_2");
  run_training(make_train_context(one.experiment, one.train), a.path().string(), one.resolved, false, {});
  run_training(make_train_context(two.experiment, two.train), b.path().string(), two.resolved, false, {});
  EXPECT_EQ(read_text(a.file("dataset.bin")), read_text(b.file("dataset.bin")));
  EXPECT_EQ(read_text(a.file("model.bin")), read_text(b.file("model.bin")));
}

TEST(Training, QueryAllActionsAndOnlineVariantsRun) {
  const TrainSetup s = make_setup({"train.query_all_actions=true", "train.label=advantage", "train.online=true",
                                   "train.iterations=2", "train.points_per_iteration=3", "train.oracle_replan=false"});
  TempDir dir("variants");
  const auto records =
      run_training(make_train_context(s.experiment, s.train), dir.path().string(), s.resolved, false, {});
  ASSERT_EQ(records.size(), 2u);
  // Every feasible action of each sampled state is labelled: far more points than states.
  EXPECT_GT(records[0].data_points, 3u * 5u);
  EXPECT_GT(records[1].data_points, records[0].data_points);
  // Advantage labels are centred per state: over all data their mean is ~0.
  double sum = 0;
  const auto data = load_dataset(dir.file("dataset.bin"));
  for (const auto& d : data) sum += d.q;
  EXPECT_NEAR(sum / static_cast<double>(data.size()), 0.0, 1e-4);
}

TEST(Training, TrainingSetCapSubsamplesDeterministically) {
  const TrainSetup s = make_setup({"train.max_train_points=10", "train.iterations=2"});
  TempDir a("cap_a"), b("cap_b");
  run_training(make_train_context(s.experiment, s.train), a.path().string(), s.resolved, false, {});
  run_training(make_train_context(s.experiment, s.train), b.path().string(), s.resolved, false, {});
  EXPECT_EQ(read_text(a.file("model.bin")), read_text(b.file("model.bin")));
  const TrainSetup uncapped = make_setup({"train.iterations=2"});
  TempDir c("cap_c");
  run_training(make_train_context(uncapped.experiment, uncapped.train), c.path().string(), uncapped.resolved, false,
               {});
  EXPECT_NE(read_text(a.file("model.bin")), read_text(c.file("model.bin"))) << "the cap must change what is fitted";
}

/// Data of `states` states with 1..7 actions each, over two iterations.
std::vector<DataPoint> grouped_data(int states) {
  std::vector<DataPoint> data;
  for (int s = 0; s < states; ++s)
    for (int a = 0; a < 1 + s % 7; ++a) {
      DataPoint d;
      d.iteration = s < states / 2 ? 1 : 2;
      d.state = static_cast<std::uint32_t>(s % (states / 2));
      d.q = static_cast<float>(a);
      data.push_back(d);
    }
  return data;
}

TEST(Training, StateSubsampleKeepsWholeStatesAndRowSubsampleExactlyTheCap) {
  const std::vector<DataPoint> data = grouped_data(40);
  TrainConfig train;
  train.max_train_points = 50;
  const auto rows = training_rows(data, train, 3);
  EXPECT_EQ(rows.size(), 50u);
  EXPECT_TRUE(std::is_sorted(rows.begin(), rows.end()));
  train.subsample = "states";
  const auto kept = training_rows(data, train, 3);
  ASSERT_TRUE(std::is_sorted(kept.begin(), kept.end()));
  EXPECT_GE(kept.size(), 50u);
  EXPECT_LT(kept.size(), 50u + 7u);  // stops at the first state that reaches the cap
  // Every kept state keeps all its rows: the groups match the full data's sizes of those states.
  const StateGroups all = state_groups(data, training_rows(data, TrainConfig{}, 3));
  ASSERT_EQ(all.size(), 40u);
  std::size_t covered = 0;
  for (std::uint32_t g : state_groups(data, kept)) covered += g;
  EXPECT_EQ(covered, kept.size());
  for (std::size_t k = 0; k < kept.size(); ++k) {
    const DataPoint& d = data[kept[k]];
    for (std::size_t j = 0; j < data.size(); ++j) {
      if (data[j].iteration == d.iteration && data[j].state == d.state) {
        EXPECT_TRUE(std::binary_search(kept.begin(), kept.end(), j)) << "row " << j << " of a kept state was dropped";
      }
    }
  }
  // Deterministic for a seed, different for another.
  EXPECT_EQ(training_rows(data, train, 3), kept);
  EXPECT_NE(training_rows(data, train, 4), kept);
}

TEST(Training, SelectionWindowAveragesTheIterationsBeforeIt) {
  std::vector<IterationRecord> records;
  for (double v : {0.10, 0.30, 0.10, 0.20, 0.21, 0.22}) {
    IterationRecord r;
    r.iteration = static_cast<int>(records.size()) + 1;
    r.validation.mean = v;
    records.push_back(r);
  }
  EXPECT_EQ(select_iteration(records, 1), 1u);  // the lucky spike
  EXPECT_EQ(select_iteration(records, 3), 5u);  // the last of the steady ones
  EXPECT_NEAR(selection_score(records, 5, 3), 0.21, 1e-12);
  EXPECT_NEAR(selection_score(records, 0, 3), 0.10, 1e-12);  // fewer iterations at the start
}

TEST(Training, PairwiseObjectiveWithStateSubsampleTrainsAndResumesIdentically) {
  const TrainSetup s = make_setup({"train.query_all_actions=true", "train.label=advantage", "train.iterations=2",
                                   "train.points_per_iteration=4", "train.oracle_replan=false",
                                   "train.regressor=xgboost_boosted", "train.boost.objective=pairwise",
                                   "train.subsample=states", "train.max_train_points=60", "train.selection_window=2"});
  TempDir a("pairwise_a"), b("pairwise_b");
  run_training(make_train_context(s.experiment, s.train), a.path().string(), s.resolved, false, {});
  // b: the first iteration, then a resume.
  TrainSetup first = s;
  first.train.iterations = 1;
  run_training(make_train_context(first.experiment, first.train), b.path().string(), first.resolved, false, {});
  run_training(make_train_context(s.experiment, s.train), b.path().string(), s.resolved, true, {});
  EXPECT_EQ(read_text(a.file("model.bin")), read_text(b.file("model.bin")));
  EXPECT_EQ(read_text(a.file("dataset.bin")), read_text(b.file("dataset.bin")));
  const auto data = load_dataset(a.file("dataset.bin"));
  ASSERT_FALSE(data.empty());
  for (const auto& d : data) EXPECT_LT(d.state, 4u) << "a state index names the data point unit of its iteration";
  EXPECT_EQ(nlohmann::json::parse(read_text(a.file("training.json")))["selection_window"], 2);
}

TEST(Training, LearnerRolloutsRankedPairwiseAreThreadIndependent) {
  // The real-map preset's learner (configs/real2d_train.yaml): a few actions per state valued by the
  // current learner's roll-outs, ordered pairwise.
  const std::vector<std::string> sets = {"train.actions_per_state=4", "train.rollout=learner", "train.iterations=2",
                                         "train.points_per_iteration=6", "train.boost.objective=pairwise"};
  std::vector<std::string> one = sets, two = sets;
  one.push_back("threads=1"), two.push_back("threads=2");
  const TrainSetup a = make_setup(one), b = make_setup(two);
  TempDir da("rollout_1"), db("rollout_2");
  const auto records =
      run_training(make_train_context(a.experiment, a.train), da.path().string(), a.resolved, false, {});
  run_training(make_train_context(b.experiment, b.train), db.path().string(), b.resolved, false, {});
  ASSERT_EQ(records.size(), 2u);
  EXPECT_LE(records[0].data_points, 6u * 4u) << "at most 4 labelled actions for each of the 6 states";
  EXPECT_GT(records[0].data_points, 6u) << "several actions per state";
  EXPECT_EQ(read_text(da.file("dataset.bin")), read_text(db.file("dataset.bin")));
  EXPECT_EQ(read_text(da.file("model.bin")), read_text(db.file("model.bin")));
}

TEST(Training, LearnerKeysAreChecked) {
  auto error_of = [](const std::vector<std::string>& sets) {
    try {
      make_setup(sets);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of({"train.subsample=actions"}).find("train.subsample"), std::string::npos);
  EXPECT_NE(error_of({"train.selection_window=0"}).find("train.selection_window"), std::string::npos);
  EXPECT_NE(error_of({"train.boost.objective=pairwise"}).find("train.boost.objective"), std::string::npos)
      << "one action per state has nothing to compare";
  EXPECT_NE(
      error_of({"train.query_all_actions=true", "train.regressor=random_forest", "train.boost.objective=pairwise"})
          .find("xgboost_boosted"),
      std::string::npos);
}

/// End to end through the CLI: kill -9 a training run at random points, resume, and compare with an
/// uninterrupted run.
TEST(TrainingCli, KillNineAndResumeFinishesWithTheSameModel) {
  TempDir dir("kill9");
  write_text(dir.file("train.yaml"), std::string(kTrainConfig) + "\n");
  const std::string bin = EXPLORE_BINARY;
  const std::string sets = " --set train.iterations=6 --set train.points_per_iteration=150";
  const std::string ref = dir.file("ref"), run = dir.file("run");
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(std::system(("'" + bin + "' train --config '" + dir.file("train.yaml") + "' --out '" + ref + "'" + sets +
                         " >/dev/null 2>&1")
                            .c_str()),
            0);
  const auto full_ms =
      std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - t0).count();
  auto iterations_done = [&] {
    std::ifstream in(run + "/training.json");
    if (!in) return 0;
    return nlohmann::json::parse(in).value("iterations_done", 0);
  };
  // Kill at random points (seeded, so a failure can be rerun): once the run has committed at least
  // `stage` iterations (polling training.json, so every kill makes progress), after a random delay of
  // up to one iteration's time, which lands anywhere inside an iteration or its commit. The iteration
  // time is estimated from the uninterrupted run, but the machine's load can change by 30x between that
  // run and these (CI runs tests side by side): when a run finishes before its kill lands, it is thrown
  // away and started again with delays a quarter as long, so that the test always interrupts.
  int interrupted = 0;
  std::mt19937 kill_points(20261213);
  long max_delay_ms = std::max<long>(1, full_ms / 6);
  int stage = 0;
  for (int attempt = 0; attempt < 16 && interrupted < 3; ++attempt) {
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      const int devnull = ::open("/dev/null", O_WRONLY);
      dup2(devnull, 1), dup2(devnull, 2);
      if (stage == 0)
        execl(bin.c_str(), bin.c_str(), "train", "--config", dir.file("train.yaml").c_str(), "--out", run.c_str(),
              "--set", "train.iterations=6", "--set", "train.points_per_iteration=150", static_cast<char*>(nullptr));
      else
        execl(bin.c_str(), bin.c_str(), "train", "--resume", run.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(full_ms * 20 + 60000);
    while ((iterations_done() < stage || !std::filesystem::exists(run + "/config.json")) &&
           std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    std::this_thread::sleep_for(
        std::chrono::milliseconds(std::uniform_int_distribution<long>(0, max_delay_ms)(kill_points)));
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    if (WIFSIGNALED(status) && iterations_done() < 6) {
      ++interrupted, ++stage;
    } else if (interrupted < 3) {
      std::filesystem::remove_all(run);
      stage = 0, interrupted = 0;
      max_delay_ms = std::max<long>(1, max_delay_ms / 4);
    }
  }
  EXPECT_GE(interrupted, 3) << "kills did not land before the run finished (uninterrupted run: " << full_ms << " ms)";
  ASSERT_TRUE(std::filesystem::exists(run + "/config.json")) << "the first run was killed before it wrote anything";
  ASSERT_EQ(std::system(("'" + bin + "' train --resume '" + run + "' >/dev/null 2>&1").c_str()), 0);
  EXPECT_EQ(read_text(ref + "/model.bin"), read_text(run + "/model.bin"));
  EXPECT_EQ(read_text(ref + "/dataset.bin"), read_text(run + "/dataset.bin"));
  const auto j = nlohmann::json::parse(read_text(run + "/training.json"));
  EXPECT_EQ(j["iterations_done"], 6);
}

/// Through the CLI: resuming a finished run reuses it, unless its model is one this build cannot load
/// (a run of an older build), which is said in one line instead of being kept as if it were usable.
TEST(TrainingCli, ResumingAFinishedRunChecksItsModel) {
  TempDir dir("resume_finished");
  write_text(dir.file("train.yaml"), std::string(kTrainConfig) + "\n");
  const std::string bin = EXPLORE_BINARY, run = dir.file("run");
  const std::string out = " >'" + dir.file("out.txt") + "' 2>'" + dir.file("err.txt") + "'";
  ASSERT_EQ(std::system(("'" + bin + "' train --config '" + dir.file("train.yaml") + "' --out '" + run +
                         "' --set train.iterations=2" + out)
                            .c_str()),
            0);
  ASSERT_EQ(std::system(("'" + bin + "' train --resume '" + run + "'" + out).c_str()), 0);
  EXPECT_NE(read_text(dir.file("out.txt")).find("nothing to resume"), std::string::npos);
  // The model as a build before model format 4 wrote it: refused, naming the file and what to do.
  write_checked_file(run + "/model.bin", "model", 3, std::string("\x0d\0\0\0random_forest\x00\0\0\0", 21));
  const int rc = std::system(("'" + bin + "' train --resume '" + run + "'" + out).c_str());
  EXPECT_EQ(WEXITSTATUS(rc), 2);
  const std::string err = read_text(dir.file("err.txt"));
  EXPECT_NE(err.find(run + "/model.bin: "), std::string::npos) << err;
  EXPECT_NE(err.find("train afresh with --out"), std::string::npos) << err;
}

}  // namespace
}  // namespace explore
