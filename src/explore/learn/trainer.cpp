#include "explore/learn/trainer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "explore/core/bytes.h"
#include "explore/core/checked_file.h"
#include "explore/core/cluster.h"
#include "explore/core/error.h"
#include "explore/core/files.h"
#include "explore/core/memory.h"
#include "explore/core/parallel.h"
#include "explore/core/rng.h"
#include "explore/core/splits.h"
#include "explore/learn/learned_policy.h"
#include "explore/policy/heuristic.h"
#include "explore/policy/oracle_policy.h"

namespace explore {

namespace {
constexpr std::uint32_t kDatasetVersion = 1;
constexpr std::uint32_t kCheckpointVersion = 1;
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
}  // namespace

void save_dataset(const std::vector<DataPoint>& data, const std::string& path) {
  // Little-endian raw records: 16 floats, q, iteration.
  std::string payload;
  const std::uint64_t n = data.size();
  payload.append(reinterpret_cast<const char*>(&n), sizeof n);
  for (const auto& d : data) {
    payload.append(reinterpret_cast<const char*>(d.features.data()), sizeof(float) * kFeatureCount);
    payload.append(reinterpret_cast<const char*>(&d.q), sizeof d.q);
    payload.append(reinterpret_cast<const char*>(&d.iteration), sizeof d.iteration);
  }
  write_checked_file(path, "dataset", kDatasetVersion, payload);
}

std::vector<DataPoint> load_dataset(const std::string& path) {
  const std::string payload = read_checked_file(path, "dataset", kDatasetVersion);
  constexpr std::size_t kRecord = sizeof(float) * kFeatureCount + sizeof(float) + sizeof(std::uint32_t);
  std::uint64_t n = 0;
  if (payload.size() < sizeof n) throw InputError(path + ": truncated dataset");
  std::memcpy(&n, payload.data(), sizeof n);
  // Divide, not multiply: a fuzzed count times the record size can wrap around and match (fuzz_checkpoint).
  const std::size_t body = payload.size() - sizeof n;
  if (n > body / kRecord || body != n * kRecord) throw InputError(path + ": dataset size does not match its record count");
  std::vector<DataPoint> data(n);
  const char* p = payload.data() + sizeof n;
  for (auto& d : data) {
    std::memcpy(d.features.data(), p, sizeof(float) * kFeatureCount);
    p += sizeof(float) * kFeatureCount;
    std::memcpy(&d.q, p, sizeof d.q);
    p += sizeof d.q;
    std::memcpy(&d.iteration, p, sizeof d.iteration);
    p += sizeof d.iteration;
  }
  return data;
}

void save_iteration_checkpoint(const IterationCheckpoint& c, const std::string& path) {
  ByteWriter w;
  const IterationRecord& r = c.record;
  w.put<std::int32_t>(r.iteration);
  w.put<double>(r.beta);
  w.put<std::uint64_t>(r.data_points);
  w.put<double>(r.validation.mean), w.put<double>(r.validation.low), w.put<double>(r.validation.high);
  w.put<std::int32_t>(r.validation.n);
  w.put<double>(r.collect_seconds), w.put<double>(r.train_seconds), w.put<double>(r.validate_seconds);
  w.put<double>(r.wall_seconds);
  w.put_vector(c.data);
  write_checked_file(path, "checkpoint", kCheckpointVersion, w.take());
}

IterationCheckpoint load_iteration_checkpoint(const std::string& path) {
  const std::string payload = read_checked_file(path, "checkpoint", kCheckpointVersion);
  IterationCheckpoint c;
  IterationRecord& r = c.record;
  try {
    ByteReader in(payload);
    r.iteration = in.get<std::int32_t>();
    r.beta = in.get<double>();
    r.data_points = in.get<std::uint64_t>();
    r.validation.mean = in.get<double>(), r.validation.low = in.get<double>(), r.validation.high = in.get<double>();
    r.validation.n = in.get<std::int32_t>();
    r.collect_seconds = in.get<double>(), r.train_seconds = in.get<double>(), r.validate_seconds = in.get<double>();
    r.wall_seconds = in.get<double>();
    c.data = in.get_vector<DataPoint>();
    if (!in.done()) throw InputError(path + ": checkpoint has trailing bytes");
  } catch (const std::logic_error&) {
    throw InputError(path + ": truncated checkpoint");
  }
  if (r.iteration < 1 || r.data_points < c.data.size())
    throw InputError(path + ": checkpoint record is inconsistent (iteration " + std::to_string(r.iteration) + ")");
  for (const auto& d : c.data)
    if (d.iteration != static_cast<std::uint32_t>(r.iteration))
      throw InputError(path + ": checkpoint holds a data point of another iteration");
  return c;
}

double mixture_beta(const TrainConfig& train, int iteration) { return std::pow(1.0 - train.alpha, iteration - 1); }

double oracle_q_label(const Episode& ep, int a, const OracleConfig& oracle) {
  const std::size_t gain = oracle_q_gain(ep.instance, ep.coverage.covered(), ep.visited, ep.current(), ep.config.budget,
                                         ep.cost, ep.config.horizon - ep.step, a, oracle);
  return static_cast<double>(gain) / static_cast<double>(ep.instance.coverable);
}

double policy_q_label(const Episode& ep, int a, Policy& policy, std::uint64_t seed) {
  // Replay the state into a fresh episode (cheap next to the roll-out), then continue with the policy.
  Episode replay(ep.instance, ep.config);
  for (std::size_t k = 1; k < ep.path.size(); ++k) replay.apply(ep.path[k]);
  double total = replay.apply(a);
  Rng rng(seed);
  while (replay.step < ep.config.horizon) {
    const auto feasible = replay.feasible_actions();
    if (feasible.empty()) break;
    total += replay.apply(policy.select(replay, feasible, rng));
  }
  return total;
}

std::vector<DataPoint> collect_data_point(const TrainContext& ctx, int iteration, int index,
                                          const std::shared_ptr<const QModel>& learner) {
  const TrainContext& e = ctx;
  Rng rng(derive_seed(e.seed, "datapoint", {static_cast<std::uint64_t>(iteration), static_cast<std::uint64_t>(index)}));
  const int T = e.episode.horizon;
  for (int attempt = 0; attempt < 20; ++attempt) {
    const ProblemInstance& inst = ctx.train_instances[rng.index(ctx.train_instances.size())];
    const int t = static_cast<int>(rng.integer(1, T));
    const bool oracle_rollin = rng.uniform() < mixture_beta(ctx.train, iteration);
    std::unique_ptr<Policy> rollin;
    if (oracle_rollin) rollin = std::make_unique<OraclePolicy>(ctx.train.oracle.replan);
    else if (learner) rollin = std::make_unique<LearnedPolicy>(learner, "learner");
    else rollin = std::make_unique<RandomPolicy>();
    Episode ep(inst, e.episode);
    bool stuck = false;
    while (ep.step < t - 1) {
      const auto feasible = ep.feasible_actions();
      if (feasible.empty()) {
        stuck = true;
        break;
      }
      ep.apply(rollin->select(ep, feasible, rng));
    }
    const auto feasible = stuck ? std::vector<int>{} : ep.feasible_actions();
    if (feasible.empty()) continue;  // this draw reached no decision; draw again (deterministically)
    const std::vector<FeatureVector> features = compute_features(ep, feasible);
    std::vector<std::size_t> chosen;
    if (ctx.train.query_all_actions) {
      for (std::size_t i = 0; i < feasible.size(); ++i) chosen.push_back(i);
    } else {
      // k distinct actions by a partial Fisher-Yates shuffle (k = 1: one uniformly random action).
      std::vector<std::size_t> order(feasible.size());
      for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
      const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(ctx.train.actions_per_state), order.size());
      for (std::size_t i = 0; i < k; ++i) {
        std::swap(order[i], order[i + rng.index(order.size() - i)]);
        chosen.push_back(order[i]);
      }
    }
    const std::string& who = ctx.train.rollout;
    const bool learner_rollout =
        learner && (who == "learner" || (who == "mixture" && rng.uniform() >= mixture_beta(ctx.train, iteration)));
    std::vector<DataPoint> out;
    for (std::size_t i : chosen) {
      const int a = feasible[i];
      DataPoint d;
      d.features = features[i];
      if (learner_rollout) {
        LearnedPolicy rollout(learner, "learner");
        d.q = static_cast<float>(policy_q_label(ep, a, rollout, rng.next()));
      } else {
        d.q = static_cast<float>(oracle_q_label(ep, a, ctx.train.oracle));
      }
      d.iteration = static_cast<std::uint32_t>(iteration);
      out.push_back(d);
    }
    if (ctx.train.label == "advantage") {
      double mean = 0;
      for (const auto& d : out) mean += d.q;
      mean /= static_cast<double>(out.size());
      for (auto& d : out) d.q = static_cast<float>(d.q - mean);
    }
    return out;
  }
  return {};
}

MeanCI validate_model(const TrainContext& ctx, const std::shared_ptr<const QModel>& model, int threads) {
  // One unit per validation episode, over the MPI ranks (if any) and their threads.
  const auto payloads = Cluster::map_all(ctx.validation_instances.size(), threads, [&](std::size_t i) {
    LearnedPolicy policy(model, "validation");
    const auto r = run_episode(ctx.validation_instances[i], policy, ctx.episode,
                               stream_episode_seed(ctx.seed, Stream::Dev, i));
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

/// The iteration with the best validation mean (the first of equals).
std::size_t best_record(const std::vector<IterationRecord>& records) {
  std::size_t best = 0;
  for (std::size_t k = 0; k < records.size(); ++k)
    if (records[k].validation.mean > records[best].validation.mean) best = k;
  return best;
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
          {"validation", {{"mean", r.validation.mean}, {"ci95", {r.validation.low, r.validation.high}}, {"n", r.validation.n}}},
          {"collect_seconds", r.collect_seconds},
          {"train_seconds", r.train_seconds},
          {"validate_seconds", r.validate_seconds},
          {"wall_seconds", r.wall_seconds}};
}


}  // namespace

std::vector<IterationRecord> run_training(const TrainContext& ctx, const std::string& dir, const std::string& config_json,
                                          bool resume, const std::function<void(const IterationRecord&)>& on_iteration) {
  // Under MPI every rank runs this loop on the same data; only rank 0 writes the run's files.
  const bool writer = Cluster::root();
  if (writer) ensure_directory(dir + "/models");
  const int threads = resolve_threads(ctx.threads);
  std::vector<IterationRecord> records;
  std::vector<DataPoint> data;
  if (writer) ensure_directory(dir + "/data");
  const std::string json_path = dir + "/training.json";
  auto write_summary = [&](const std::vector<IterationRecord>& done) {
    const std::size_t best = best_record(done);
    nlohmann::json j;
    j["version"] = EXPLORE_VERSION;
    j["iterations_planned"] = ctx.train.iterations;
    j["iterations_done"] = done.back().iteration;
    j["best_iteration"] = done[best].iteration;
    j["best_validation"] = done[best].validation.mean;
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
          throw InputError(part + ": records " + std::to_string(c.record.data_points) + " points so far, the earlier checkpoints and this one hold " +
                           std::to_string(data.size() + c.data.size()));
        QModel::load(model_path(dir, k));  // verifies the model file; the last one is loaded again below
        records.push_back(c.record);
        data.insert(data.end(), c.data.begin(), c.data.end());
      } catch (const InputError& e) {
        if (writer)
          std::fprintf(stderr, "warning: %s; resuming after iteration %d\n", e.what(), k - 1);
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
      const std::string best_path = model_path(dir, records[best_record(records)].iteration);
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
    const auto units = Cluster::map_all(static_cast<std::size_t>(ctx.train.points_per_iteration), threads, [&](std::size_t j) {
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
    std::vector<std::size_t> rows(train_set.size());
    for (std::size_t k = 0; k < rows.size(); ++k) rows[k] = k;
    const auto cap = static_cast<std::size_t>(ctx.train.max_train_points);
    if (cap > 0 && rows.size() > cap) {
      Rng pick(derive_seed(ctx.seed, "subsample", {static_cast<std::uint64_t>(i)}));
      for (std::size_t k = 0; k < cap; ++k) std::swap(rows[k], rows[k + pick.index(rows.size() - k)]);
      rows.resize(cap);
      std::sort(rows.begin(), rows.end());
    }
    std::vector<FeatureVector> x;
    std::vector<float> y;
    for (std::size_t k : rows) x.push_back(train_set[k].features), y.push_back(train_set[k].q);
    auto model = std::make_shared<const QModel>(
        QModel::train(x, y, ctx.train.regressor, derive_seed(ctx.seed, "forest", {static_cast<std::uint64_t>(i)}), threads));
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
    const std::size_t best = best_record(records);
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
