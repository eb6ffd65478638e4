#pragma once
// `explore oracle-gap`: the clairvoyant oracle against the exact optimum of its problem, on a config's
// instances made small enough to solve exactly (docs/ORACLE.md).
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "explore/experiment/experiment.h"

namespace explore {

struct OracleGapOptions {
  /// Per-instance limit of the exact search; an instance it cuts short is marked "not proven optimal"
  /// and left out of the ratios.
  double time_limit_s = 30.0;
};

struct OracleGapMember {
  double exponent = 1.0;
  std::size_t gain = 0;           ///< plan_gcb with this exponent
  std::size_t improved_gain = 0;  ///< the same plan after local search
};

struct OracleGapInstance {
  std::string label;
  std::size_t world = 0, node_set = 0;
  /// Not empty: the instance could not be built (e.g. no node sees an object) and was left out.
  std::string skipped;
  std::size_t candidates = 0;  ///< nodes reachable within the budget with something to gain
  std::size_t exact_gain = 0;
  bool proven_optimal = false;
  std::size_t expanded = 0;
  double exact_seconds = 0;
  std::size_t gcb_gain = 0;  ///< GCB alone (exponent 1, no local search): the oracle before the family
  double gcb_seconds = 0;
  std::size_t oracle_gain = 0;  ///< plan_oracle with the config's oracle.* (the chosen plan)
  double oracle_seconds = 0;
  std::vector<OracleGapMember> members;
};

struct OracleGapSummary {
  std::size_t instances = 0, skipped = 0, proven = 0;
  double oracle_mean_ratio = 0, oracle_worst_ratio = 1, gcb_mean_ratio = 0, gcb_worst_ratio = 1;
  std::size_t oracle_optimal = 0, gcb_optimal = 0;  ///< proven instances where the plan reaches the optimum
};

/// Gain ratio of a plan to the optimum (1 when the optimum gains nothing).
double gain_ratio(std::size_t gain, std::size_t optimum);

/// Runs every instance of `config` (its split, its threads): the exact search, GCB alone, each family
/// member with and without local search, and plan_oracle with config.policy.oracle, all from the
/// start state of an episode (the start scan taken). Results are in instance order for any thread
/// count (times aside).
std::vector<OracleGapInstance> run_oracle_gap(const ExperimentConfig& config, const OracleGapOptions& options,
                                              const std::function<void(std::size_t, std::size_t)>& progress);

OracleGapSummary summarize_oracle_gap(const std::vector<OracleGapInstance>& instances);

/// Writes DIR/oracle_gap.json: the resolved config (`config_json`, as results.json records it), the
/// summary and every instance.
void write_oracle_gap_json(const std::string& path, const std::string& config_json, const OracleGapOptions& options,
                           const std::vector<OracleGapInstance>& instances, const OracleGapSummary& summary);

/// The one-line summary the command prints.
std::string oracle_gap_line(const OracleGapSummary& summary);

}  // namespace explore
