#pragma once
// Writing an evaluation out: results.json (the scripting contract), pictures and a Markdown report.
#include <nlohmann/json.hpp>
#include <string>

#include "explore/eval/evaluate.h"
#include "explore/experiment/experiment.h"

namespace explore {

/// The results.json document: per policy `final` {mean, ci95: [low, high], n}, `per_step` (mean
/// cumulative reward after each step 1..T), `per_step_ci95`, `mean_path_length`, `mean_budget_share`
/// (mean path length / budget), `stranded` (episodes whose robot stopped on its way, travel.known:
/// belief), `final_per_instance` and `paired` (per other policy: this one minus it on the same
/// instances, {mean, ci95, unit, units}, eval/paired.h); `gap_shares` (per learned policy: the best heuristic and its
/// share of the gap to `vs_hallucinating_oracle` and `vs_oracle`, where those ran); plus `split` (dev or test),
/// `streams` (the seed tags of train, dev, test and prior), `config` (the full resolved configuration), `instances`,
/// `coverable_fraction`, `wall_seconds`, `threads`, `version`.
nlohmann::json results_json(const Evaluation& eval, const ExperimentConfig& config, const nlohmann::json& resolved);

/// One line for tables: what a policy is, from its Policy::about() text ("heuristic, λ = 0.1",
/// "ExpLOre-API: labels from learner roll-outs, ...", "clairvoyant, re-planning, planner ...").
std::string about_summary(const std::string& about);

/// Writes `results` (the results_json document, as text) to results.json, and curves.png, one
/// snapshots_<policy>.png per policy and report.md into `dir`.
void write_report(const Evaluation& eval, const ExperimentConfig& config, const std::string& results,
                  const std::string& dir);

}  // namespace explore
