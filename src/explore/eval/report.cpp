#include "explore/eval/report.h"

#include <cctype>
#include <cstdio>
#include <sstream>

#include "explore/core/files.h"
#include "explore/eval/draw.h"
#include "explore/eval/export3d.h"
#include "explore/eval/render3d.h"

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

}  // namespace

nlohmann::json results_json(const Evaluation& eval, const ExperimentConfig& c, const nlohmann::json& resolved) {
  nlohmann::json j;
  j["version"] = EXPLORE_VERSION;
  j["config"] = resolved;
  j["instances"] = c.instance_count();
  j["threads"] = eval.threads;
  j["wall_seconds"] = eval.wall_seconds;
  j["coverable_fraction"] = {{"mean", eval.coverable_fraction.mean},
                             {"ci95", {eval.coverable_fraction.low, eval.coverable_fraction.high}}};
  nlohmann::json policies = nlohmann::json::object();
  for (const auto& p : eval.policies) {
    nlohmann::json pj;
    pj["final"] = {{"mean", p.final.mean}, {"ci95", {p.final.low, p.final.high}}, {"n", p.final.n}};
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
    double cost = 0;
    for (double x : p.final_cost) cost += x;
    pj["mean_path_length"] = p.final_cost.empty() ? 0.0 : cost / p.final_cost.size();
    policies[p.name] = pj;
  }
  j["policies"] = policies;
  return j;
}

void write_report(const Evaluation& eval, const ExperimentConfig& c, const nlohmann::json& resolved,
                  const std::string& dir) {
  ensure_directory(dir);
  write_file_atomic(dir + "/results.json", results_json(eval, c, resolved).dump(2) + "\n");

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
        draw_snapshots(*inst.world, inst.nodes, p.snapshots, title, png);
      }
    }

  std::ostringstream md;
  md << "# Evaluation report\n\n" << title.str() << ". Seed " << c.seed << ", " << eval.threads << " thread(s), "
     << eval.wall_seconds << " s.\n\n";
  md << "Cumulative reward = ΔF summed over the steps, normalised by F(V) (the coverage all nodes together "
        "reach; here on average " << eval.coverable_fraction.mean * 100 << "% of all object cells).\n\n";
  md << "| policy | final reward (mean) | 95% CI | mean path length |\n|---|---|---|---|\n";
  std::vector<const PolicyEvaluation*> order;
  for (const auto& p : eval.policies) order.push_back(&p);
  std::sort(order.begin(), order.end(), [](auto* a, auto* b) { return a->final.mean > b->final.mean; });
  for (const auto* p : order) {
    double cost = 0;
    for (double x : p->final_cost) cost += x;
    char buf[256];
    std::snprintf(buf, sizeof buf, "| %s | %.4f | [%.4f, %.4f] | %.1f |\n", p->name.c_str(), p->final.mean,
                  p->final.low, p->final.high, p->final_cost.empty() ? 0.0 : cost / p->final_cost.size());
    md << buf;
  }
  md << "\n![cumulative reward](curves.png)\n\n";
  if (eval.snapshot_instance)
    for (const auto& p : eval.policies) md << "![" << p.name << "](snapshots_" << file_safe(p.name) << ".png)\n\n";
  write_file_atomic(dir + "/report.md", md.str());
}

}  // namespace explore
