#include "explore/eval/oracle_gap.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "explore/error.h"
#include "explore/core/files.h"
#include "explore/core/parallel.h"
#include "explore/episode/episode.h"
#include "explore/experiment/instances.h"
#include "explore/oracle/coverage_sets.h"
#include "explore/oracle/exact.h"
#include "explore/oracle/local_search.h"
#include "explore/oracle/oracle.h"

namespace explore {

double gain_ratio(std::size_t gain, std::size_t optimum) {
  return optimum == 0 ? 1.0 : static_cast<double>(gain) / static_cast<double>(optimum);
}

std::vector<OracleGapInstance> run_oracle_gap(const ExperimentConfig& c, const OracleGapOptions& options,
                                              const std::function<void(std::size_t, std::size_t)>& progress) {
  const auto worlds = build_worlds(c);
  const std::size_t n = static_cast<std::size_t>(c.instance_count());
  std::vector<OracleGapInstance> out(n);
  using Clock = std::chrono::steady_clock;
  auto seconds_since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  parallel_for(
      n, resolve_threads(c.threads),
      [&](std::size_t i) {
        const std::size_t w = i / static_cast<std::size_t>(c.node_sets), k = i % static_cast<std::size_t>(c.node_sets);
        OracleGapInstance& r = out[i];
        r.world = w, r.node_set = k;
        ProblemInstance inst;
        try {
          inst = build_eval_instance(c, worlds[w], w, k);
        } catch (const InputError& e) {  // a small node set that sees nothing: say so, go on
          r.label = "world " + std::to_string(w) + " / node set " + std::to_string(k);
          r.skipped = e.what();
          return;
        }
        const Episode ep(inst, c.episode);  // the start scan taken, as every policy starts
        const auto& covered = ep.coverage.covered();
        const int current = ep.current(), steps = c.episode.horizon - ep.step;
        const double budget = ep.remaining_budget();
        r.label = inst.label;
        r.candidates = plan_candidates(inst, covered, ep.visited, current, budget).size();
        const ExactPlan exact = plan_exact(inst, covered, ep.visited, current, budget, steps, options.time_limit_s);
        r.exact_gain = exact.plan.gain, r.proven_optimal = exact.proven_optimal, r.expanded = exact.expanded;
        r.exact_seconds = exact.seconds;
        Clock::time_point t = Clock::now();
        r.gcb_gain = plan_gcb(inst, covered, ep.visited, current, budget, steps, 1.0).gain;
        r.gcb_seconds = seconds_since(t);
        t = Clock::now();
        r.oracle_gain = plan_oracle(inst, covered, ep.visited, current, budget, steps, c.policy.oracle).gain;
        r.oracle_seconds = seconds_since(t);
        for (double e : c.policy.oracle.exponents) {
          OraclePlan plan = plan_gcb(inst, covered, ep.visited, current, budget, steps, e);
          OracleGapMember m;
          m.exponent = e, m.gain = plan.gain;
          m.improved_gain = improve_plan(inst, covered, ep.visited, current, budget, steps, std::move(plan)).gain;
          r.members.push_back(m);
        }
      },
      [&](std::size_t done) {
        if (progress) progress(done, n);
      });
  return out;
}

OracleGapSummary summarize_oracle_gap(const std::vector<OracleGapInstance>& instances) {
  OracleGapSummary s;
  s.instances = instances.size();
  double oracle_sum = 0, gcb_sum = 0;
  for (const auto& r : instances) {
    s.skipped += !r.skipped.empty();
    if (!r.skipped.empty() || !r.proven_optimal) continue;
    ++s.proven;
    const double o = gain_ratio(r.oracle_gain, r.exact_gain), g = gain_ratio(r.gcb_gain, r.exact_gain);
    oracle_sum += o, gcb_sum += g;
    s.oracle_worst_ratio = std::min(s.oracle_worst_ratio, o);
    s.gcb_worst_ratio = std::min(s.gcb_worst_ratio, g);
    s.oracle_optimal += r.oracle_gain == r.exact_gain;
    s.gcb_optimal += r.gcb_gain == r.exact_gain;
  }
  if (s.proven > 0)
    s.oracle_mean_ratio = oracle_sum / static_cast<double>(s.proven),
    s.gcb_mean_ratio = gcb_sum / static_cast<double>(s.proven);
  return s;
}

void write_oracle_gap_json(const std::string& path, const std::string& config_json, const OracleGapOptions& options,
                           const std::vector<OracleGapInstance>& instances, const OracleGapSummary& s) {
  using nlohmann::json;
  json j;
  j["what"] =
      "gain (objects newly covered after the start scan) of the exact optimum, of GCB alone and of the oracle's "
      "plan; ratios are over the instances proven optimal";
  j["time_limit_s"] = options.time_limit_s;
  j["summary"] = {{"instances", s.instances},
                  {"skipped", s.skipped},
                  {"proven_optimal", s.proven},
                  {"not_proven_optimal", s.instances - s.skipped - s.proven},
                  {"oracle",
                   {{"mean_ratio", s.proven ? json(s.oracle_mean_ratio) : json(nullptr)},
                    {"worst_ratio", s.proven ? json(s.oracle_worst_ratio) : json(nullptr)},
                    {"at_optimum", s.oracle_optimal}}},
                  {"gcb",
                   {{"mean_ratio", s.proven ? json(s.gcb_mean_ratio) : json(nullptr)},
                    {"worst_ratio", s.proven ? json(s.gcb_worst_ratio) : json(nullptr)},
                    {"at_optimum", s.gcb_optimal}}}};
  json rows = json::array();
  for (const auto& r : instances) {
    if (!r.skipped.empty()) {
      rows.push_back({{"label", r.label}, {"world", r.world}, {"node_set", r.node_set}, {"skipped", r.skipped}});
      continue;
    }
    json members = json::array();
    for (const auto& m : r.members)
      members.push_back({{"exponent", m.exponent}, {"gain", m.gain}, {"improved_gain", m.improved_gain}});
    rows.push_back({{"label", r.label},
                    {"world", r.world},
                    {"node_set", r.node_set},
                    {"candidates", r.candidates},
                    {"exact",
                     {{"gain", r.exact_gain},
                      {"proven_optimal", r.proven_optimal},
                      {"expanded", r.expanded},
                      {"seconds", r.exact_seconds}}},
                    {"gcb", {{"gain", r.gcb_gain}, {"seconds", r.gcb_seconds}}},
                    {"oracle", {{"gain", r.oracle_gain}, {"seconds", r.oracle_seconds}}},
                    {"members", members}});
  }
  j["instances"] = rows;
  j["config"] = json::parse(config_json);
  write_file_atomic(path, j.dump(1) + "\n");
}

std::string oracle_gap_line(const OracleGapSummary& s) {
  char line[320];
  std::snprintf(
      line, sizeof line,
      "oracle-gap: %zu instances (%zu skipped), %zu proven optimal; oracle mean %.4f worst %.4f (%zu at the optimum); "
      "GCB alone mean %.4f worst %.4f (%zu)",
      s.instances, s.skipped, s.proven, s.oracle_mean_ratio, s.oracle_worst_ratio, s.oracle_optimal, s.gcb_mean_ratio,
      s.gcb_worst_ratio, s.gcb_optimal);
  return line;
}

}  // namespace explore
