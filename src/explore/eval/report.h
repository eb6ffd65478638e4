#pragma once
// Writing an evaluation out: results.json (the scripting contract), pictures and a Markdown report.
#include <nlohmann/json.hpp>
#include <string>

#include "explore/config/experiment.h"
#include "explore/eval/evaluate.h"

namespace explore {

/// The results.json document: per policy `final` {mean, ci95: [low, high], n}, `per_step` (mean
/// cumulative reward after each step 1..T), `per_step_ci95`, `mean_path_length`; plus `config` (the
/// full resolved configuration), `instances`, `coverable_fraction`, `wall_seconds`, `threads`, `version`.
nlohmann::json results_json(const Evaluation& eval, const ExperimentConfig& config, const nlohmann::json& resolved);

/// Writes results.json, curves.png, one snapshots_<policy>.png per policy and report.md into `dir`.
void write_report(const Evaluation& eval, const ExperimentConfig& config, const nlohmann::json& resolved,
                  const std::string& dir);

}  // namespace explore
