#pragma once
// Episodes out and back in: episodes.jsonl holds one line per (instance, policy) episode with
// everything needed to check it without our code (world, node poses, path, per-step reward and cost),
// and replay_episode() re-runs one and compares it with the record exactly.
#include <cstdint>
#include <string>
#include <vector>

#include "explore/eval/evaluate.h"
#include "explore/experiment/experiment.h"

namespace explore {

/// One line of episodes.jsonl.
struct EpisodeRecord {
  std::size_t instance = 0, world = 0, node_set = 0;
  std::string policy;
  std::uint64_t seed = 0;
  std::vector<Pose> nodes;
  std::vector<int> path;
  std::vector<double> step_reward;        ///< ΔF / F(V) of steps 1..T (0 once no action is feasible)
  std::vector<double> cumulative_reward;  ///< after steps 1..T
  std::vector<double> cumulative_cost;    ///< path length after steps 1..T
  std::size_t coverable = 0;              ///< F(V) in object cells
};

/// Writes DIR/episodes.jsonl: instances in order, policies in config order within each. Each line:
/// {"instance", "policy", "seed", "world": {"index", "source", "kind", "generator" and its "seed" | "file"},
///  "node_set", "dims", "nodes": [[x, y, heading] (2D) | [x, y, z, heading, pitch, roll] (3D)],
///  "frames" (recorded sequences: each node's frame index), "path": [node indices],
///  "path_poses", "step_reward", "cumulative_reward", "cumulative_cost", "coverable", "objects",
///  "final", and "diagnostics" for a policy that reports per-decision numbers (the hallucinating oracle:
///  "ess", "worlds_valued")}. Doubles are written with 17 significant digits, so they read back bit for bit.
void write_episodes_jsonl(const Evaluation& eval, const ExperimentConfig& config, const std::string& path);

/// Reads every line; throws InputError naming the file and line for anything malformed.
std::vector<EpisodeRecord> read_episodes_jsonl(const std::string& path);

/// The configuration of an `explore eval` run as `explore replay` reads it: the "config" object of its
/// results.json (the resolved configuration), validated as a config file is (read_experiment, the
/// train section, no unknown keys), its policies checked against `registry`. Throws InputError naming
/// the file.
ExperimentConfig read_results_config(const std::string& results_path, std::shared_ptr<const PolicyRegistry> registry);

struct ReplayOutcome {
  bool nodes_match = false, path_match = false, rewards_match = false, costs_match = false;
  std::string detail;  ///< the first difference, if any
  EpisodeResult result;
  bool ok() const { return nodes_match && path_match && rewards_match && costs_match; }
};

/// Rebuilds the record's instance from the run's `config`: its world and node set, drawn from the seed.
std::shared_ptr<const ProblemInstance> rebuild_instance(const ExperimentConfig& config, const EpisodeRecord& record);

/// Re-runs the record's policy with its seed on `instance` (snapshots after `snapshot_steps`) and
/// compares node poses, path, per-step and cumulative rewards and costs exactly. `observer`, if any,
/// watches the re-run (the HTML report's trace).
ReplayOutcome replay_episode(const ExperimentConfig& config, const ProblemInstance& instance,
                             const EpisodeRecord& record, const std::vector<int>& snapshot_steps,
                             EpisodeObserver* observer = nullptr);

}  // namespace explore
