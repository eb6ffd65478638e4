#include "explore/eval/report.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "explore/core/files.h"
#include "explore/report/draw.h"
#include "explore/io/export3d.h"
#include "explore/eval/paired.h"
#include "explore/report/render3d.h"

namespace explore {

namespace {
/// Policy names may hold paths (explore:out/model.bin); file names keep letters, digits, '-' and '_'.
std::string file_safe(const std::string& name) {
  std::string out;
  for (char c : name) out.push_back(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' ? c : '_');
  return out;
}

/// The last snapshot of a 3D episode for standard viewers: PREFIX_belief.bt (OctoMap) and
/// PREFIX_covered.ply (the object surface voxels the path covered).
void export_snapshot_3d(const ProblemInstance& inst, const PolicyEvaluation& p, const BeliefConfig& belief_config,
                        const std::string& prefix) {
  if (p.snapshots.empty()) return;
  const Snapshot& last = p.snapshots.back();
  EvidenceGrid belief(inst.world->geometry, belief_config);
  for (std::uint32_t cell = 0; cell < last.probability.size(); ++cell)
    if (last.probability[cell] != belief.probability(cell)) belief.set_probability(cell, last.probability[cell]);
  save_belief_octomap(belief, prefix + "_belief.bt");
  std::vector<std::uint8_t> covered(inst.object_count(), 0);
  for (int node : last.path)
    for (std::uint32_t id : inst.object_hits[node]) covered[id] = 1;
  std::vector<std::uint32_t> cells;
  for (std::uint32_t id = 0; id < covered.size(); ++id)
    if (covered[id]) cells.push_back(inst.object_cells[id]);
  save_voxels_ply(inst.world->geometry, cells, std::vector<std::array<std::uint8_t, 3>>(cells.size(), {40, 170, 60}),
                  prefix + "_covered.ply");
}

nlohmann::json ci_json(double low, double high) { return nlohmann::json::array({low, high}); }

/// The mean over instances of diagnostic `name` at decision `step` (0-based), and how many instances
/// reached it.
std::pair<double, std::size_t> mean_diagnostic(const PolicyEvaluation& p, const std::string& name, std::size_t step) {
  double sum = 0;
  std::size_t n = 0;
  for (const auto& per_instance : p.diagnostics)
    for (const auto& [key, values] : per_instance)
      if (key == name && step < values.size()) sum += values[step], ++n;
  return {n ? sum / static_cast<double>(n) : 0.0, n};
}

/// Per decision, the mean over the instances that reached it of the posterior's diagnostics (the
/// hallucinating oracle's log loss, accuracy and ESS), or null for a policy without them.
nlohmann::json posterior_json(const PolicyEvaluation& p) {
  if (mean_diagnostic(p, "posterior_log_loss", 0).second == 0) return nullptr;
  nlohmann::json j{{"what",
                    "the posterior's predicted occupancy of the cells the path has not observed, against the "
                    "truth: log loss in nats per cell (p clamped to [0.001, 0.999]), accuracy of p > 0.5, "
                    "and the effective sample size; per decision, mean over the instances that reached it"}};
  for (const char* key : {"log_loss", "accuracy", "ess", "instances"}) j[key] = nlohmann::json::array();
  for (std::size_t step = 0;; ++step) {
    const auto [loss, n] = mean_diagnostic(p, "posterior_log_loss", step);
    if (n == 0) break;
    j["log_loss"].push_back(loss);
    j["accuracy"].push_back(mean_diagnostic(p, "posterior_accuracy", step).first);
    j["ess"].push_back(mean_diagnostic(p, "ess", step).first);
    j["instances"].push_back(n);
  }
  return j;
}

}  // namespace

std::string about_summary(const std::string& about_text) {
  const nlohmann::json a = nlohmann::json::parse(about_text, nullptr, false);
  if (!a.is_object()) return "unknown";
  const std::string kind = a.value("kind", std::string("unknown"));
  std::ostringstream s;
  auto planner = [&](const nlohmann::json& p) {
    s << "planner exponents " << p.value("exponents", nlohmann::json::array()).dump() << ", local search "
      << p.value("local_search", std::string("?"));
  };
  if (kind == "heuristic") {
    s << "heuristic, λ = " << a.value("lambda", 0.0);
  } else if (kind == "learned") {
    s << a.value("algorithm", std::string("unrecorded"));
    if (a.contains("label_source")) {
      s << ": labels from " << a["label_source"].get<std::string>() << " roll-outs, "
        << a.value("label", std::string("?")) << ", "
        << (a["actions_per_state"].is_string() ? std::string("every action")
                                               : a["actions_per_state"].dump() + " actions")
        << " per state, " << a.value("regressor", std::string("?"));
      if (a.contains("objective")) s << " (" << a["objective"].get<std::string>() << ")";
    }
  } else if (kind == "clairvoyant" && a.contains("planner")) {
    s << "clairvoyant, " << (a.value("replan", true) ? "re-planning" : "open loop") << ", ";
    planner(a["planner"]);
  } else {
    s << kind;
    if (a.contains("what")) s << ": " << a["what"].get<std::string>();
    if (a.contains("posterior"))
      s << " (posterior " << a["posterior"].get<std::string>() << ", K = " << a.value("pool_size", 0) << ")";
  }
  return s.str();
}

namespace {

/// The learned policies' shares of the gap from the best heuristic to each reference that was run.
nlohmann::json gap_shares_json(const Evaluation& eval, const ExperimentConfig& c) {
  nlohmann::json out = nlohmann::json::object();
  const auto best = best_heuristic(eval);
  if (!best) return out;
  const auto worlds = instance_worlds(eval);
  const auto heuristic = final_rewards(eval.policies[*best]);
  for (const auto& learned : eval.policies) {
    if (learned.name.rfind("explore:", 0) != 0) continue;
    nlohmann::json j;
    j["best_heuristic"] = eval.policies[*best].name;
    for (const auto& reference : eval.policies) {
      if (reference.name != "hallucinating_oracle" && reference.name != "oracle") continue;
      const GapShare g = gap_share(final_rewards(learned), heuristic, final_rewards(reference), worlds,
                                   derive_seed(c.seed, "gap_share_bootstrap"));
      nlohmann::json gj = {{"defined", g.defined}, {"unit", g.unit}, {"units", g.units}};
      if (g.defined) {
        // JSON has no infinity: an unbounded end is null, and the note says why.
        gj["share"] = g.share;
        gj["ci95"] = nlohmann::json::array({g.low_unbounded ? nlohmann::json(nullptr) : nlohmann::json(g.low),
                                            g.high_unbounded ? nlohmann::json(nullptr) : nlohmann::json(g.high)});
        if (g.low_unbounded || g.high_unbounded)
          gj["ci95_note"] =
              "a null bound is unbounded: in more than 2.5% of the resamples the reference is not above "
              "the best heuristic";
      } else {
        gj["share"] = nullptr;
        gj["why"] = g.why;
      }
      j["vs_" + reference.name] = gj;
    }
    out[learned.name] = j;
  }
  return out;
}

}  // namespace

nlohmann::json results_json(const Evaluation& eval, const ExperimentConfig& c, const nlohmann::json& resolved) {
  nlohmann::json j;
  j["version"] = EXPLORE_VERSION;
  j["config"] = resolved;
  j["instances"] = c.instance_count();
  j["split"] = stream_name(c.split);
  nlohmann::json streams = nlohmann::json::object();  // the seed tags behind each stream (core/splits.h)
  for (Stream st : kStreams) {
    const StreamTags tags = stream_tags(st);
    streams[stream_name(st)] = {{"world", tags.world}, {"node_set", tags.node_set}, {"episode", tags.episode}};
  }
  j["streams"] = streams;
  j["threads"] = eval.threads;
  j["wall_seconds"] = eval.wall_seconds;
  j["coverable_fraction"] = {{"mean", eval.coverable_fraction.mean},
                             {"ci95", {eval.coverable_fraction.low, eval.coverable_fraction.high}}};
  nlohmann::json policies = nlohmann::json::object();
  for (const auto& p : eval.policies) {
    nlohmann::json pj;
    // These intervals are over instances (Student t); the paired ones below are clustered by world.
    pj["final"] = {
        {"mean", p.final.mean}, {"ci95", {p.final.low, p.final.high}}, {"n", p.final.n}, {"unit", "instance"}};
    pj["about"] = nlohmann::json::parse(p.about, nullptr, false);
    if (!pj["about"].is_object()) pj["about"] = {{"kind", "unknown"}};
    nlohmann::json per_step = nlohmann::json::array(), per_ci = nlohmann::json::array();
    for (const auto& m : p.per_step) {
      per_step.push_back(m.mean);
      per_ci.push_back({m.low, m.high});
    }
    nlohmann::json finals = nlohmann::json::array();  // instance order: paired comparisons between policies
    for (const auto& e : p.episodes) finals.push_back(e.back());
    pj["final_per_instance"] = finals;
    pj["per_step"] = per_step;
    pj["per_step_ci95"] = per_ci;
    pj["per_step_ci95_unit"] = "instance";
    double cost = 0;
    for (double x : p.final_cost) cost += x;
    pj["mean_path_length"] = p.final_cost.empty() ? 0.0 : cost / p.final_cost.size();
    // The share of the budget driven, and how many robots stopped on their way (belief travel only).
    pj["mean_budget_share"] = p.final_cost.empty() ? 0.0 : cost / p.final_cost.size() / c.episode.budget;
    pj["stranded"] = std::count(p.stranded.begin(), p.stranded.end(), std::uint8_t{1});
    if (const nlohmann::json posterior = posterior_json(p); !posterior.is_null()) pj["posterior"] = posterior;
    nlohmann::json paired = nlohmann::json::object();  // this policy minus each other, on the same instances
    for (const auto& q : eval.policies) {
      if (&q == &p) continue;
      const PairedDifference d = paired_difference(final_rewards(p), final_rewards(q), instance_worlds(eval));
      paired[q.name] = {{"mean", d.difference.mean},
                        {"ci95", ci_json(d.difference.low, d.difference.high)},
                        {"unit", d.unit},
                        {"units", d.units}};
    }
    pj["paired"] = paired;
    policies[p.name] = pj;
  }
  j["policies"] = policies;
  j["gap_shares"] = gap_shares_json(eval, c);
  return j;
}

namespace {

/// The section on the hallucinating oracle's posterior (its per-decision diagnostics), or "".
/// The section on the hallucinating oracle's posterior, from results.json's per-decision summary
/// (posterior_json), or "".
std::string posterior_section(const Evaluation& eval, const nlohmann::json& recorded) {
  std::ostringstream md;
  if (!recorded.is_object() || !recorded.contains("policies")) return "";
  for (const auto& p : eval.policies) {
    const auto it = recorded["policies"].find(p.name);
    if (it == recorded["policies"].end() || !it->contains("posterior")) continue;
    const nlohmann::json& post = (*it)["posterior"];
    md << "\nThe posterior of " << p.name << ", against the truth on the cells its path has not observed (mean over "
       << "the instances that reached the decision; log loss in nats per cell, its predicted occupancy clamped to "
          "[0.001, 0.999]; accuracy of p > 0.5; ESS = 1 / Σ w²):\n\n"
          "| decision | log loss | accuracy | ESS | instances |\n|---|---|---|---|---|\n";
    const std::size_t last = post["log_loss"].size();
    std::vector<std::size_t> steps;  // decisions 1, 5, 10 and the last, each once
    for (std::size_t step : {std::size_t{0}, std::size_t{4}, std::size_t{9}, last - 1})
      if (step < last && (steps.empty() || step > steps.back())) steps.push_back(step);
    for (std::size_t step : steps) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "| %zu | %.4f | %.4f | %.1f | %zu |\n", step + 1,
                    post["log_loss"][step].get<double>(), post["accuracy"][step].get<double>(),
                    post["ess"][step].get<double>(), post["instances"][step].get<std::size_t>());
      md << buf;
    }
  }
  return md.str();
}

}  // namespace

void write_report(const Evaluation& eval, const ExperimentConfig& c, const std::string& results,
                  const std::string& dir) {
  ensure_directory(dir);
  write_file_atomic(dir + "/results.json", results);

  const std::string source = c.world.name();
  std::ostringstream title;
  title << source << ": T = " << c.episode.horizon << ", B = " << c.episode.budget << ", |A| = " << c.nodes << ", "
        << c.instance_count() << " instances";
  std::vector<Curve> curves;
  for (const auto& p : eval.policies) curves.push_back({p.name, p.per_step});
  draw_curves(curves, title.str(), dir + "/curves.png");
  if (eval.snapshot_instance)
    for (const auto& p : eval.policies) {
      const std::string title = p.name + " on instance " + std::to_string(c.snapshot_instance);
      const std::string png = dir + "/snapshots_" + file_safe(p.name) + ".png";
      const ProblemInstance& inst = *eval.snapshot_instance;
      if (inst.world->geometry.volumetric()) {
        draw_snapshots_3d(inst, p.snapshots, title, png, c.episode.belief.occupied_above);
        export_snapshot_3d(inst, p, c.episode.belief, dir + "/" + file_safe(p.name));
      } else {
        draw_snapshots(*inst.world, inst.nodes, p.snapshots, title, png, c.travel);
      }
    }

  std::ostringstream md;
  md << "# Evaluation report\n\n"
     << title.str() << ", split " << stream_name(c.split) << ". Seed " << c.seed << ", " << eval.threads
     << " thread(s), " << eval.wall_seconds << " s.\n\n";
  const nlohmann::json recorded = nlohmann::json::parse(results, nullptr, false);
  if (recorded.is_object() && recorded.contains("test_looks")) {
    const auto& t = recorded["test_looks"];
    md << "This configuration's test split has now been evaluated " << t["count"].get<int>() << " time"
       << (t["count"].get<int>() == 1 ? "" : "s") << " (log: " << t["log"].get<std::string>() << ", config hash "
       << t["config_hash"].get<std::string>() << ", commit " << t["commit"].get<std::string>() << ").\n\n";
  }
  md << "Cumulative reward = ΔF summed over the steps, normalised by F(V) (the coverage all nodes together "
        "reach; here on average "
     << eval.coverable_fraction.mean * 100 << "% of all object cells).\n\n";
  md << "| policy | what it is | final reward (mean) | 95% CI (over instances) | mean path length |\n"
        "|---|---|---|---|---|\n";
  std::vector<const PolicyEvaluation*> order;
  for (const auto& p : eval.policies) order.push_back(&p);
  std::sort(order.begin(), order.end(), [](auto* a, auto* b) { return a->final.mean > b->final.mean; });
  for (const auto* p : order) {
    double cost = 0;
    for (double x : p->final_cost) cost += x;
    char buf[256];
    std::snprintf(buf, sizeof buf, " | %.4f | [%.4f, %.4f] | %.1f |\n", p->final.mean, p->final.low, p->final.high,
                  p->final_cost.empty() ? 0.0 : cost / p->final_cost.size());
    md << "| " << p->name << " | " << about_summary(p->about) << buf;
  }
  if (const auto best = best_heuristic(eval)) {
    const PolicyEvaluation& h = eval.policies[*best];
    const auto worlds = instance_worlds(eval);
    md << "\nPaired differences to the best heuristic (" << h.name << "), on the same instances; the 95% CI "
       << "treats the " << clustering_unit(worlds) << " as the unit (Student t over its means):\n\n| policy | minus "
       << h.name << " | 95% CI |\n|---|---|---|\n";
    for (const auto* p : order) {
      if (p == &h) continue;
      const PairedDifference d = paired_difference(final_rewards(*p), final_rewards(h), worlds);
      char buf[256];
      std::snprintf(buf, sizeof buf, "| %s | %+.4f | [%+.4f, %+.4f] |\n", p->name.c_str(), d.difference.mean,
                    d.difference.low, d.difference.high);
      md << buf;
    }
    const nlohmann::json shares = gap_shares_json(eval, c);
    for (const auto& [learned, sj] : shares.items())
      for (const char* ref : {"vs_hallucinating_oracle", "vs_oracle"}) {
        if (!sj.contains(ref)) continue;
        const auto& g = sj[ref];
        md << "\nShare of the gap from " << h.name << " to " << std::string(ref).substr(3) << " that " << learned
           << " closes: ";
        if (!g["defined"].get<bool>()) {
          md << "n/a (" << g["why"].get<std::string>() << ").\n";
          continue;
        }
        // A null bound is unbounded: resamples without a gap to divide by.
        auto bound = [](const nlohmann::json& x, const char* side) {
          if (x.is_null()) return std::string(side);
          char b[32];
          std::snprintf(b, sizeof b, "%.3f", x.get<double>());
          return std::string(b);
        };
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.3f", g["share"].get<double>());
        md << buf << ", 95% CI [" << bound(g["ci95"][0], "-unbounded") << ", " << bound(g["ci95"][1], "unbounded")
           << "] (bootstrap over " << g["units"].get<int>() << " " << g["unit"].get<std::string>() << "s).\n";
      }
  }
  md << posterior_section(eval, recorded);
  md << "\n![cumulative reward](curves.png)\n\n";
  if (eval.snapshot_instance)
    for (const auto& p : eval.policies) md << "![" << p.name << "](snapshots_" << file_safe(p.name) << ".png)\n\n";
  write_file_atomic(dir + "/report.md", md.str());
}

}  // namespace explore
