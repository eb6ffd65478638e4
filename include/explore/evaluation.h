#pragma once
// explore::run_evaluation, the offline API behind `explore eval`: every policy of a configuration on
// the same instances of one split, with the results.json document the CLI writes (docs/CONFIG.md,
// "results.json"). The CLI is a thin shell over it. Cost: the configuration's instances × policies
// episodes, spread over `threads`.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "explore/error.h"

namespace explore {

struct EvaluationOptions {
  std::string config_path;             ///< a configuration file; empty = every default
  std::vector<std::string> overrides;  ///< KEY=VALUE, as --set
  int threads = -1;                    ///< −1: the configuration's `threads`; 0 = all cores
  std::string split = "dev";           ///< "dev" (make choices here) or "test" (final numbers, once)
  /// where results.json, curves, snapshots and report.md go; empty: nowhere. While the evaluation runs,
  /// out_dir/eval_checkpoint keeps each finished instance, so that a run interrupted and started again
  /// resumes (the same results, bit for bit; docs/CONFIG.md, "Evaluation"); it is removed at the end.
  /// An evaluation with a callback: policy keeps nothing (its code cannot be fingerprinted).
  std::string out_dir;
  bool episodes = false;  ///< also write out_dir/episodes.jsonl (explore replay reads it)
  /// split "test" with an out_dir: the log that records each test evaluation (time, commit, config
  /// hash, policies); results.json and report.md say how many times this config's test split has been
  /// evaluated. Empty = test_looks.jsonl in out_dir's parent.
  std::string test_log;
  /// Also write out_dir/report.html (docs/REPORT.md): the table and curves, and with `episodes` a viewer
  /// of every episode, which re-runs each one to trace it (about the time of the evaluation again).
  bool html = true;
  /// Called once before the episodes run, with a one-line summary of what runs ("dev split, 20 instances x 3
  /// policies, T = ..."), and after each instance with (done, total).
  std::function<void(const std::string&)> on_start;
  std::function<void(std::size_t, std::size_t)> progress;
  /// After each instance whose episodes report.html has traced, with (done, total).
  std::function<void(std::size_t, std::size_t)> html_progress;
};

/// One policy's final reward: the mean over instances of the reward after T steps, with its 95% CI.
struct PolicyOutcome {
  std::string name;
  double mean = 0, low = 0, high = 0;
  std::vector<double> final_per_instance;
};

struct EvaluationOutcome {
  std::vector<PolicyOutcome> policies;  ///< in the configuration's order
  std::string results_json;             ///< the results.json document (also written to out_dir)
  int test_looks = 0;                   ///< split "test": this config's test evaluations so far, this one included
  std::string test_log;                 ///< and the log that counts them
  bool html_written = false;            ///< out_dir/report.html was written
  std::string html_skipped;             ///< why not, when `html` asked for it (a build without the page)
  std::size_t html_largest_episode_bytes = 0;  ///< the biggest episode data file beside report.html
  /// True on the process that holds the results: always without MPI; rank 0 under mpirun, where the
  /// other ranks return an empty outcome after doing their share.
  bool root = true;
};

/// Reads and checks the configuration with the CLI's rules (unknown keys and a `split` key refused),
/// runs the evaluation and writes the files. Throws InputError naming the file or field.
EvaluationOutcome run_evaluation(const EvaluationOptions& options);

/// Reads and checks a configuration with explore eval's rules (the same errors) and returns it
/// resolved, every default filled in, as a JSON document (results.json's "config").
std::string resolve_configuration(const std::string& config_path, const std::vector<std::string>& overrides = {});

}  // namespace explore
