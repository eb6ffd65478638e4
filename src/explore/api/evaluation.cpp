#include "explore/evaluation.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iterator>

#include "explore/api/api_policies.h"
#include "explore/core/checked_file.h"
#include "explore/learn/cluster.h"
#include "explore/error.h"
#include "explore/core/files.h"
#include "explore/core/splits.h"
#include "explore/eval/episodes.h"
#include "explore/eval/evaluate.h"
#include "explore/eval/html_report.h"
#include "explore/eval/report.h"
#include "explore/eval/test_looks.h"
#include "explore/experiment/config_tree.h"
#include "explore/experiment/experiment.h"
#include "explore/learn/trainer.h"
#include "explore/version.h"

namespace explore {

namespace {

// What an evaluation's kept instances must have been made with: the resolved configuration (but the
// thread count, which changes no result), the version and commit of the build, and the bytes of every
// file it reads besides the worlds (each explore:MODEL, the hallucinating oracle's prior config).
std::string evaluation_fingerprint(const nlohmann::json& resolved, const ExperimentConfig& config) {
  nlohmann::json problem = resolved;
  problem.erase("threads");
  std::string text = problem.dump() + "\n" + EXPLORE_VERSION_STRING + "\n" + build_commit();
  auto add_file = [&](const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    text += "\n" + path + " " + std::to_string(fnv1a64(bytes));
  };
  for (const std::string& p : config.policies)
    if (p.rfind("explore:", 0) == 0) add_file(p.substr(8));
  if (!config.prior.file.empty()) add_file(config.prior.file);
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a64(text)));
  return hex;
}

}  // namespace

EvaluationOutcome run_evaluation(const EvaluationOptions& o) {
  ConfigTree tree = ConfigTree::load(o.config_path, o.overrides);
  if (o.threads >= 0) tree.apply_override("threads=" + std::to_string(o.threads));
  refuse_split_key(tree, "explore eval");
  parse_eval_split(o.split, "--split");
  tree.apply_override("split=" + o.split);
  const ExperimentConfig config = read_experiment(tree, api_policies());
  read_train_config(tree);  // a config may carry the train section it was trained with
  tree.check_unknown_keys();
  if (o.episodes && o.out_dir.empty()) throw InputError("--episodes: needs an output directory");
  if (Cluster::root() && !o.out_dir.empty()) ensure_directory(o.out_dir);
  // A callback policy (Python code) cannot be fingerprinted: such an evaluation keeps nothing, rather
  // than resume with instances its callback may have made before it was changed.
  const bool callbacks = std::any_of(config.policies.begin(), config.policies.end(),
                                     [](const std::string& p) { return p.rfind("callback:", 0) == 0; });
  const EvalCheckpoint checkpoint =
      o.out_dir.empty() || callbacks
          ? EvalCheckpoint{}
          : EvalCheckpoint(o.out_dir + "/eval_checkpoint", evaluation_fingerprint(tree.resolved(), config));
  if (o.on_start) {
    char line[200];
    std::snprintf(line, sizeof line, "%s split, %d instances x %zu policies, T = %d, B = %g, |A| = %d", o.split.c_str(),
                  config.instance_count(), config.policies.size(), config.episode.horizon, config.episode.budget,
                  config.nodes);
    std::string summary = line;
    if (const std::size_t kept = checkpoint.count(static_cast<std::size_t>(config.instance_count())))
      summary += ", resuming: " + std::to_string(kept) + " finished earlier (" + checkpoint.dir() + ")";
    o.on_start(summary);
  }
  const bool test_look = o.split == "test" && !o.out_dir.empty();
  const std::string test_log = o.test_log.empty() ? default_test_log(o.out_dir) : o.test_log;
  if (test_look && Cluster::root())
    count_test_looks(test_log, tree.resolved());  // a damaged log: refused before the run
  const Evaluation eval = evaluate(config, o.progress, checkpoint);
  EvaluationOutcome out;
  out.root = Cluster::root();
  if (!out.root) return out;
  nlohmann::json results = results_json(eval, config, tree.resolved());
  if (test_look) {
    const TestLook look = record_test_look(test_log, tree.resolved(), o.config_path, o.out_dir, config.policies);
    results["test_looks"] = {{"count", look.looks},
                             {"log", look.log},
                             {"commit", build_commit()},
                             {"config_hash", test_split_hash(tree.resolved())}};
    out.test_looks = look.looks;
    out.test_log = look.log;
  }
  out.results_json = results.dump(2) + "\n";
  if (!o.out_dir.empty()) write_report(eval, config, out.results_json, o.out_dir);
  if (o.episodes) write_episodes_jsonl(eval, config, o.out_dir + "/episodes.jsonl");
  if (o.html && !o.out_dir.empty()) {
    const HtmlReportOutcome html = write_html_report(o.out_dir, config.policy_registry, o.episodes, config.threads,
                                                     o.episodes ? o.html_progress : nullptr);
    out.html_written = html.written;
    out.html_skipped = html.skipped;
    out.html_largest_episode_bytes = html.largest_episode_bytes;
  }
  checkpoint.remove();  // everything it held is in the results now
  for (const PolicyEvaluation& p : eval.policies) {
    PolicyOutcome r{p.name, p.final.mean, p.final.low, p.final.high, {}};
    for (const auto& e : p.episodes) r.final_per_instance.push_back(e.empty() ? 0.0 : e.back());
    out.policies.push_back(std::move(r));
  }
  return out;
}

std::string resolve_configuration(const std::string& config_path, const std::vector<std::string>& overrides) {
  ConfigTree tree = ConfigTree::load(config_path, overrides);
  refuse_split_key(tree, "explore eval");
  read_experiment(tree, api_policies());
  read_train_config(tree);
  tree.check_unknown_keys();
  return tree.resolved().dump(2);
}

}  // namespace explore
