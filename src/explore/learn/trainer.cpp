// ExpLOre's training loop: iterations of data collection (learn/data_collection.cpp), regression,
// validation on the dev stream, and the crash-safe files of every iteration (learn/training_files.h).
#include "explore/learn/trainer.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "explore/core/bytes.h"
#include "explore/learn/cluster.h"
#include "explore/error.h"
#include "explore/core/files.h"
#include "explore/core/parallel.h"
#include "explore/core/rng.h"
#include "explore/core/splits.h"
#include "explore/learn/learned_policy.h"

namespace explore {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
}  // namespace

std::string describe_training(const TrainConfig& t) {
  nlohmann::json j;
  j["algorithm"] = t.rollout == "oracle" ? "ExpLOre" : t.rollout == "learner" ? "ExpLOre-API" : "ExpLOre-mixture";
  j["label_source"] = t.rollout;
  j["label"] = t.label;
  j["actions_per_state"] = t.query_all_actions ? nlohmann::json("all") : nlohmann::json(t.actions_per_state);
  j["regressor"] = t.regressor.kind;
  if (t.regressor.kind == "xgboost_boosted") j["objective"] = t.regressor.params<BoostConfig>().objective;
  j["oracle"] = {{"exponents", t.oracle.exponents},
                 {"local_search", local_search_name(t.oracle.local_search)},
                 {"replan", t.oracle.replan}};
  j["online"] = t.online;
  j["validation_stream"] = stream_name(Stream::Validation);
  return j.dump();
}

MeanCI validate_model(const TrainContext& ctx, const std::shared_ptr<const QModel>& model, int threads) {
  // One unit per validation episode, over the MPI ranks (if any) and their threads.
  const auto payloads = Cluster::map_all(ctx.validation_instances.size(), threads, [&](std::size_t i) {
    LearnedPolicy policy(model, "validation");
    const auto r = run_episode(ctx.validation_instances[i], policy, ctx.episode,
                               stream_episode_seed(ctx.seed, Stream::Validation, i));
    ByteWriter w;
    w.put<double>(r.cumulative_reward.back());
    return w.take();
  });
  std::vector<double> finals;
  for (const auto& p : payloads) finals.push_back(ByteReader(p).get<double>());
  return mean_ci95(finals);
}

namespace {

std::string model_path(const std::string& dir, int iteration) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "iter_%03d.model", iteration);
  return dir + "/models/" + buf;
}

std::string data_part_path(const std::string& dir, int iteration) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "iter_%03d.bin", iteration);
  return dir + "/data/" + buf;
}

nlohmann::json to_json(const IterationRecord& r) {
  return {{"iteration", r.iteration},
          {"beta", r.beta},
          {"data_points", r.data_points},
          {"validation",
           {{"mean", r.validation.mean}, {"ci95", {r.validation.low, r.validation.high}}, {"n", r.validation.n}}},
          {"collect_seconds", r.collect_seconds},
          {"train_seconds", r.train_seconds},
          {"validate_seconds", r.validate_seconds},
          {"wall_seconds", r.wall_seconds}};
}

}  // namespace

double selection_score(const std::vector<IterationRecord>& records, std::size_t k, int window) {
  const std::size_t first = k + 1 >= static_cast<std::size_t>(window) ? k + 1 - static_cast<std::size_t>(window) : 0;
  double sum = 0;
  for (std::size_t j = first; j <= k; ++j) sum += records[j].validation.mean;
  return sum / static_cast<double>(k - first + 1);
}

std::size_t select_iteration(const std::vector<IterationRecord>& records, int window) {
  std::size_t best = 0;
  for (std::size_t k = 0; k < records.size(); ++k)
    if (selection_score(records, k, window) > selection_score(records, best, window)) best = k;
  return best;
}

std::vector<std::size_t> training_rows(const std::vector<DataPoint>& data, const TrainConfig& train,
                                       std::uint64_t seed) {
  std::vector<std::size_t> rows(data.size());
  for (std::size_t k = 0; k < rows.size(); ++k) rows[k] = k;
  const auto cap = static_cast<std::size_t>(train.max_train_points);
  if (cap == 0 || rows.size() <= cap) return rows;
  Rng pick(seed);
  if (train.subsample == "rows") {
    for (std::size_t k = 0; k < cap; ++k) std::swap(rows[k], rows[k + pick.index(rows.size() - k)]);
    rows.resize(cap);
    std::sort(rows.begin(), rows.end());
    return rows;
  }
  std::vector<std::pair<std::size_t, std::size_t>> states;  // [begin, end) of each state's rows
  for (std::size_t k = 0; k < data.size(); ++k)
    if (k == 0 || data[k].iteration != data[k - 1].iteration || data[k].state != data[k - 1].state)
      states.push_back({k, k + 1});
    else
      states.back().second = k + 1;
  std::vector<std::pair<std::size_t, std::size_t>> kept;
  std::size_t total = 0;
  for (std::size_t k = 0; k < states.size() && total < cap; ++k) {
    std::swap(states[k], states[k + pick.index(states.size() - k)]);
    kept.push_back(states[k]);
    total += states[k].second - states[k].first;
  }
  std::sort(kept.begin(), kept.end());
  rows.clear();
  for (const auto& [b, e] : kept)
    for (std::size_t k = b; k < e; ++k) rows.push_back(k);
  return rows;
}

StateGroups state_groups(const std::vector<DataPoint>& data, const std::vector<std::size_t>& rows) {
  StateGroups groups;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const DataPoint& d = data[rows[k]];
    if (k == 0 || d.iteration != data[rows[k - 1]].iteration || d.state != data[rows[k - 1]].state) groups.push_back(0);
    ++groups.back();
  }
  return groups;
}

std::vector<IterationRecord> run_training(const TrainContext& ctx, const std::string& dir,
                                          const std::string& config_json, bool resume,
                                          const std::function<void(const IterationRecord&)>& on_iteration) {
  // Under MPI every rank runs this loop on the same data; only rank 0 writes the run's files.
  const bool writer = Cluster::root();
  if (writer) ensure_directory(dir + "/models");
  const int threads = resolve_threads(ctx.threads);
  std::vector<IterationRecord> records;
  std::vector<DataPoint> data;
  if (writer) ensure_directory(dir + "/data");
  const std::string json_path = dir + "/training.json";
  auto write_summary = [&](const std::vector<IterationRecord>& done) {
    const std::size_t best = select_iteration(done, ctx.train.selection_window);
    nlohmann::json j;
    j["version"] = EXPLORE_VERSION;
    j["iterations_planned"] = ctx.train.iterations;
    j["iterations_done"] = done.back().iteration;
    j["best_iteration"] = done[best].iteration;
    j["best_validation"] = done[best].validation.mean;
    j["selection_window"] = ctx.train.selection_window;
    const StreamTags tags = stream_tags(Stream::Validation);  // disjoint from train, dev, test and prior
    j["validation_stream"] = {{"name", stream_name(Stream::Validation)},
                              {"world", tags.world},
                              {"node_set", tags.node_set},
                              {"episode", tags.episode},
                              {"worlds", ctx.train.validation_worlds},
                              {"node_sets", ctx.train.validation_node_sets}};
    j["best_selection_score"] = selection_score(done, best, ctx.train.selection_window);
    j["best_model"] = model_path(dir, done[best].iteration);
    j["iterations"] = nlohmann::json::array();
    for (const auto& r : done) j["iterations"].push_back(to_json(r));
    write_file_atomic(json_path, j.dump(2) + "\n");
  };
  // Resume: keep iterations 1..k whose model and checkpoint both load and verify (checked containers:
  // a truncated or corrupted file fails its checksum). The first missing one ends the scan; a damaged
  // one is reported and it and everything after it are redone.
  if (resume) {
    for (int k = 1; k <= ctx.train.iterations; ++k) {
      const std::string part = data_part_path(dir, k);
      // Checkpoints after the first unusable one are stale: remove them so that none can be kept later.
      auto drop_from_here = [&] {
        if (writer)
          for (int j = k; j <= ctx.train.iterations; ++j) std::filesystem::remove(data_part_path(dir, j));
      };
      if (!std::filesystem::exists(part)) {
        drop_from_here();
        break;
      }
      try {
        IterationCheckpoint c = load_iteration_checkpoint(part);
        if (c.record.iteration != k) throw InputError(part + ": holds iteration " + std::to_string(c.record.iteration));
        if (c.record.data_points != data.size() + c.data.size())
          throw InputError(part + ": records " + std::to_string(c.record.data_points) +
                           " points so far, the earlier checkpoints and this one hold " +
                           std::to_string(data.size() + c.data.size()));
        QModel::load(model_path(dir, k));  // verifies the model file; the last one is loaded again below
        records.push_back(c.record);
        data.insert(data.end(), c.data.begin(), c.data.end());
      } catch (const InputError& e) {
        if (writer) std::fprintf(stderr, "warning: %s; resuming after iteration %d\n", e.what(), k - 1);
        drop_from_here();
        break;
      }
    }
  }
  if (writer) write_file_atomic(dir + "/config.json", config_json);
  std::shared_ptr<const QModel> learner;
  if (!records.empty()) {
    learner = std::make_shared<const QModel>(QModel::load(model_path(dir, records.back().iteration)));
    // A kill between the checkpoint and model.bin, or a dropped iteration that was the best, leaves
    // model.bin stale: restore it (byte for byte) from the best kept iteration, and the summary.
    if (writer) {
      const std::string best_path =
          model_path(dir, records[select_iteration(records, ctx.train.selection_window)].iteration);
      std::ifstream in(best_path, std::ios::binary);
      const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      if (!in.good() && !in.eof()) throw InputError(best_path + ": cannot read");
      write_file_atomic(dir + "/model.bin", bytes);
      write_summary(records);
    }
  }

  const bool finished_before = static_cast<int>(records.size()) >= ctx.train.iterations;
  for (int i = static_cast<int>(records.size()) + 1; i <= ctx.train.iterations; ++i) {
    const auto t0 = Clock::now();
    IterationRecord rec;
    rec.iteration = i;
    rec.beta = mixture_beta(ctx.train, i);
    // Data points are pure functions of (context, iteration, index, learner): each one is a work unit
    // for any rank and thread, gathered in index order, so every rank holds the same data set.
    const auto units =
        Cluster::map_all(static_cast<std::size_t>(ctx.train.points_per_iteration), threads, [&](std::size_t j) {
          ByteWriter w;
          w.put_vector(collect_data_point(ctx, i, static_cast<int>(j), learner));
          return w.take();
        });
    std::vector<DataPoint> newest;
    for (const auto& u : units) {
      const auto part = ByteReader(u).get_vector<DataPoint>();
      newest.insert(newest.end(), part.begin(), part.end());
    }
    data.insert(data.end(), newest.begin(), newest.end());
    rec.collect_seconds = seconds_since(t0);

    const auto t1 = Clock::now();
    const std::vector<DataPoint>& train_set = ctx.train.online ? newest : data;
    if (train_set.empty()) throw InputError("train: iteration " + std::to_string(i) + " collected no data point");
    const std::vector<std::size_t> rows =
        training_rows(train_set, ctx.train, derive_seed(ctx.seed, "subsample", {static_cast<std::uint64_t>(i)}));
    std::vector<FeatureVector> x;
    std::vector<float> y;
    for (std::size_t k : rows) x.push_back(train_set[k].features), y.push_back(train_set[k].q);
    QModel trained =
        QModel::train(x, y, ctx.train.regressor, derive_seed(ctx.seed, "forest", {static_cast<std::uint64_t>(i)}),
                      threads, ctx.train.features, state_groups(train_set, rows));
    trained.set_about(describe_training(ctx.train));
    auto model = std::make_shared<const QModel>(std::move(trained));
    rec.train_seconds = seconds_since(t1);

    const auto t2 = Clock::now();
    rec.validation = validate_model(ctx, model, threads);
    rec.validate_seconds = seconds_since(t2);
    rec.data_points = data.size();
    rec.wall_seconds = seconds_since(t0);

    // Commit order: the model, then the iteration's checkpoint (record and new data: the file that
    // makes the iteration final; per iteration, so a checkpoint costs O(new data)), then the summaries.
    records.push_back(rec);
    if (writer) {
      model->save(model_path(dir, i));
      save_iteration_checkpoint({rec, newest}, data_part_path(dir, i));
    }
    const std::size_t best = select_iteration(records, ctx.train.selection_window);
    if (writer && best + 1 == records.size()) model->save(dir + "/model.bin");
    if (writer) write_summary(records);
    learner = model;
    if (on_iteration) on_iteration(rec);
  }
  // The aggregated data set, for analysis and other learners; a resume of a finished run keeps it.
  if (writer && (!finished_before || !std::filesystem::exists(dir + "/dataset.bin")))
    save_dataset(data, dir + "/dataset.bin");
  return records;
}

}  // namespace explore
