// explore::train_model (include/explore/training.h): the run folder's rules (new or resumed, finished
// or not) around learn/trainer.h's run_training.
#include "explore/training.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "explore/api/api_policies.h"
#include "explore/learn/cluster.h"
#include "explore/error.h"
#include "explore/core/files.h"
#include "explore/experiment/config_tree.h"
#include "explore/experiment/experiment.h"
#include "explore/experiment/instances.h"
#include "explore/learn/q_model.h"
#include "explore/learn/trainer.h"

namespace explore {
namespace {

/// Whether `dir` holds a run whose training.json records all `iterations` and whose final files exist.
bool finished_run(const std::string& dir, int iterations) {
  if (!std::filesystem::exists(dir + "/model.bin") || !std::filesystem::exists(dir + "/dataset.bin")) return false;
  std::ifstream in(dir + "/training.json");
  nlohmann::json j;
  try {
    in >> j;
    return j.at("iterations_done").get<int>() >= iterations;
  } catch (const std::exception&) {
    return false;  // unreadable: the full resume path reports it
  }
}

template <class... Args>
std::string format(const char* fmt, Args... args) {
  char line[400];
  std::snprintf(line, sizeof line, fmt, args...);
  return line;
}

}  // namespace

TrainingOutcome train_model(const TrainingOptions& o) {
  const bool resume = !o.resume_dir.empty();
  const std::string dir = resume ? o.resume_dir : o.out_dir;
  auto say = [&](const std::string& line) {
    if (o.on_message && Cluster::root()) o.on_message(line);
  };
  if (dir.empty()) throw InputError("train: give --out DIR (new run) or --resume DIR (continue a run)");
  if (resume && !o.out_dir.empty())
    throw InputError("train: give either a new run's folder or one to resume, not both");
  std::string config_path = o.config_path;
  if (resume) {
    if (!config_path.empty() || !o.overrides.empty())
      throw InputError("train --resume: the run's own configuration (DIR/config.json) is used; drop --config/--set");
    config_path = dir + "/config.json";
    if (!std::filesystem::exists(config_path))
      throw InputError(config_path + ": not found; nothing to resume (start a run with explore train --config --out)");
  }
  if (!resume && std::filesystem::exists(dir + "/training.json"))
    throw InputError(dir + ": holds a training run already; continue it with --resume " + dir +
                     " or choose another --out");
  ConfigTree tree = ConfigTree::load(config_path, resume ? std::vector<std::string>{} : o.overrides);
  if (o.threads >= 0) tree.apply_override("threads=" + std::to_string(o.threads));
  if (!resume) refuse_split_key(tree, "explore train");
  const ExperimentConfig experiment = read_experiment(tree, api_policies());
  const TrainConfig train = read_train_config(tree);
  if (resume) accept_legacy_generator_keys(tree, experiment);  // a run of an older build
  tree.check_unknown_keys();
  if (Cluster::root()) ensure_directory(dir);
  TrainingOutcome out;
  out.run_dir = dir;
  out.model_path = dir + "/model.bin";
  if (resume && finished_run(dir, train.iterations)) {  // no need to rebuild the instances
    try {
      QModel::load(out.model_path);
    } catch (const InputError& e) {
      throw InputError(std::string(e.what()) + "; this run cannot be used by this build: train afresh with --out");
    }
    say(format("train: %s has finished all %d iterations; nothing to resume (model.bin, dataset.bin are kept)",
               dir.c_str(), train.iterations));
    out.already_finished = true;
    return out;
  }
  say(format("train: N = %d iterations x m = %d points, %d x %d training instances, T = %d, B = %g, |A| = %d",
             train.iterations, train.points_per_iteration, train.worlds, train.node_sets, experiment.episode.horizon,
             experiment.episode.budget, experiment.nodes));
  const auto t0 = std::chrono::steady_clock::now();
  const TrainContext ctx = make_train_context(experiment, train);
  say(format("train: built %zu training and %zu validation instances in %.1f s", ctx.train_instances.size(),
             ctx.validation_instances.size(),
             std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()));
  nlohmann::json resolved = tree.resolved();
  resolved.erase("threads");  // the thread count never changes results, so a resume may use another
  const auto records = run_training(ctx, dir, resolved.dump(2) + "\n", resume, [&](const IterationRecord& r) {
    say(format("train: iteration %d/%d  beta %.3f  data %zu  validation %.4f [%.4f, %.4f]  %.1f s", r.iteration,
               train.iterations, r.beta, r.data_points, r.validation.mean, r.validation.low, r.validation.high,
               r.wall_seconds));
  });
  std::size_t best = 0;
  for (std::size_t k = 0; k < records.size(); ++k) {
    const IterationRecord& r = records[k];
    out.iterations.push_back(
        {r.iteration, r.beta, r.data_points, r.validation.mean, r.validation.low, r.validation.high, r.wall_seconds});
    if (r.validation.mean > records[best].validation.mean) best = k;
  }
  if (!records.empty()) out.best_iteration = records[best].iteration;
  say(format("best iteration %d (validation %.4f); wrote %s/model.bin, dataset.bin, training.json (%.1f s)",
             out.best_iteration, records.empty() ? 0.0 : records[best].validation.mean, dir.c_str(),
             std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()));
  return out;
}

}  // namespace explore
