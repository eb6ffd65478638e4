// explore: command-line entry point. Subcommands share one configuration system (docs/CONFIG.md);
// bad input ends with one "error: ..." line on stderr and exit status 2.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "explore/learn/cluster.h"
#include "explore/error.h"
#include "explore/core/files.h"
#include "explore/core/splits.h"
#include "explore/report/draw.h"
#include "explore/eval/episodes.h"
#include "explore/eval/html_report.h"
#include "explore/eval/oracle_gap.h"
#include "explore/eval/evaluate.h"
#include "explore/io/export3d.h"
#include "explore/report/render3d.h"
#include "explore/eval/report.h"
#include "explore/eval/test_looks.h"
#include "explore/evaluation.h"
#include "explore/training.h"
#include "explore/experiment/config_tree.h"
#include "explore/experiment/experiment.h"
#include "explore/experiment/standard_policies.h"
#include "explore/policy/policy.h"
#include "explore/io/map_import.h"

namespace {

using namespace explore;

/// A replayed episode that differs from its record: exit status 1 (the input was fine; the result is not).
struct ReplayMismatch : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Progress on stderr: a self-overwriting line on a terminal, otherwise a line every 10%.
class Progress {
 public:
  explicit Progress(std::string label) : label_(std::move(label)), tty_(isatty(STDERR_FILENO) != 0) {}
  void operator()(std::size_t done, std::size_t total) {
    if (!Cluster::root()) return;
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const int decile = static_cast<int>(10 * done / total);
    if (!tty_ && decile == last_decile_ && done != total) return;
    last_decile_ = decile;
    std::fprintf(stderr, "%s%s: %zu/%zu instances, %.1f s%s", tty_ ? "\r" : "", label_.c_str(), done, total, secs,
                 tty_ && done != total ? "" : "\n");
    std::fflush(stderr);
  }

 private:
  std::string label_;
  bool tty_;
  int last_decile_ = -1;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

ConfigTree load_config(const std::string& path, const std::vector<std::string>& sets, int threads) {
  ConfigTree tree = ConfigTree::load(path, sets);
  if (threads >= 0) tree.apply_override("threads=" + std::to_string(threads));
  return tree;
}

int run_eval(const std::string& config_path, const std::string& out_dir, const std::vector<std::string>& sets,
             int threads, bool episodes, bool html, const std::string& split, const std::string& test_log) {
  EvaluationOptions options;
  options.config_path = config_path;
  options.overrides = sets;
  options.threads = threads;
  options.split = split;
  options.out_dir = out_dir;
  options.episodes = episodes;
  options.html = html;
  options.test_log = test_log;
  options.on_start = [](const std::string& line) { std::printf("eval: %s\n", line.c_str()); };
  Progress progress("eval");
  options.progress = std::ref(progress);
  Progress html_progress("report.html");
  options.html_progress = std::ref(html_progress);
  const EvaluationOutcome outcome = run_evaluation(options);
  if (!outcome.root) return 0;
  for (const auto& p : outcome.policies)
    std::printf("%-18s final %.4f  [%.4f, %.4f]\n", p.name.c_str(), p.mean, p.low, p.high);
  std::printf("wrote %s/results.json, curves.png, snapshots_*.png, report.md%s%s\n", out_dir.c_str(),
              episodes ? ", episodes.jsonl" : "", outcome.html_written ? ", report.html" : "");
  if (outcome.html_written && episodes)
    std::printf("report.html: largest episode file %.0f KB (report/episodes/)\n",
                outcome.html_largest_episode_bytes / 1024.0);
  if (html && !outcome.html_written) std::printf("report.html skipped: %s\n", outcome.html_skipped.c_str());
  if (outcome.test_looks > 0)
    std::printf("test split of this config evaluated %d time%s (%s)\n", outcome.test_looks,
                outcome.test_looks == 1 ? "" : "s", outcome.test_log.c_str());
  return 0;
}

int run_world_export(const std::string& config_path, const std::vector<std::string>& sets, int index,
                     const std::string& out_path) {
  ConfigTree tree = load_config(config_path, sets, -1);
  const ExperimentConfig config = read_experiment(tree, standard_policies());
  read_train_config(tree);
  tree.check_unknown_keys();
  if (index < 0 || index >= config.world_count())
    throw InputError("--index: must be in [0, " + std::to_string(config.world_count()) + ")");
  const World world = build_world(config, static_cast<std::size_t>(index));
  if (!world.geometry.volumetric()) {
    save_map_yaml(world, out_path);
  } else {
    // 3D: the object voxels, as a PLY point cloud or as an OctoMap holding them occupied.
    const std::string ext = std::filesystem::path(out_path).extension().string();
    std::vector<std::uint32_t> objects;
    for (std::uint32_t i = 0; i < world.cells.size(); ++i)
      if (world.cells[i] == CellState::Occupied) objects.push_back(i);
    if (ext == ".ply") {
      save_voxels_ply(world.geometry, objects, {}, out_path);
    } else if (ext == ".bt") {
      EvidenceGrid grid(world.geometry, config.episode.belief);
      for (std::uint32_t i : objects) grid.set_probability(i, config.episode.belief.clamp_max);
      save_belief_octomap(grid, out_path);
    } else {
      throw InputError("--out: a 3D world is written as .ply (object voxels) or .bt (OctoMap), not '" + ext + "'");
    }
  }
  std::printf("wrote %s (%s)\n", out_path.c_str(), world.source.c_str());
  return 0;
}

/// Draws worlds [first, first + count) of a 2D configuration side by side at one scale.
int run_world_draw(const std::string& config_path, const std::vector<std::string>& sets, int first, int count,
                   const std::string& out_path) {
  ConfigTree tree = load_config(config_path, sets, -1);
  const ExperimentConfig config = read_experiment(tree, standard_policies());
  read_train_config(tree);
  tree.check_unknown_keys();
  if (config.world.volumetric())
    throw InputError("world draw: " + config.world.name() + " worlds are 3D; use world export");
  if (first < 0 || first >= config.world_count())
    throw InputError("--first: must be in [0, " + std::to_string(config.world_count()) + ")");
  if (count < 1) throw InputError("--count: must be at least 1");
  const int last = std::min(config.world_count(), first + count);
  std::vector<World> worlds;
  std::vector<std::string> titles;
  for (int i = first; i < last; ++i) {
    worlds.push_back(build_world(config, static_cast<std::size_t>(i)));
    const auto& g = worlds.back().geometry;
    const std::string name = config.world.from_files() ? std::filesystem::path(config.world.files[i]).stem().string()
                                                       : config.world.name() + " #" + std::to_string(i);
    char size[64];
    std::snprintf(size, sizeof size, " (%.0f x %.0f m)", g.extent_x(), g.extent_y());
    titles.push_back(name + size);
  }
  std::vector<const World*> pointers;
  for (const World& w : worlds) pointers.push_back(&w);
  draw_worlds(pointers, titles, out_path);
  std::printf("wrote %s (%d worlds)\n", out_path.c_str(), last - first);
  return 0;
}

/// Re-runs recorded episodes of an `explore eval --episodes` run and checks them bit for bit; with
/// --episode N also renders that episode's snapshots.
int run_replay(const std::string& run_dir, int episode, std::string out_dir, bool html, int threads) {
  if (html) {
    if (episode >= 0) throw InputError("--html: writes the report of every episode; leave out --episode");
    Progress progress("report");
    const HtmlReportOutcome o =
        write_html_report(run_dir, standard_policies(), true, threads < 0 ? 0 : threads, std::ref(progress));
    if (!o.written) throw InputError("--html: report.html cannot be written: " + o.skipped);
    std::printf(
        "replay: %zu episodes reproduced exactly; wrote %s/report.html (%zu worlds, largest episode file %.0f KB)\n",
        o.episodes, run_dir.c_str(), o.worlds, o.largest_episode_bytes / 1024.0);
    return 0;
  }
  const ExperimentConfig config = read_results_config(run_dir + "/results.json", standard_policies());
  const auto records = read_episodes_jsonl(run_dir + "/episodes.jsonl");
  if (episode >= static_cast<int>(records.size()))
    throw InputError("--episode: the run has " + std::to_string(records.size()) + " episodes (0-based)");
  std::size_t first = 0, last = records.size();
  if (episode >= 0) first = static_cast<std::size_t>(episode), last = first + 1;
  std::shared_ptr<const ProblemInstance> inst;
  std::size_t failed = 0;
  for (std::size_t e = first; e < last; ++e) {
    const EpisodeRecord& r = records[e];
    if (!inst || e == first || r.world != records[e - 1].world || r.node_set != records[e - 1].node_set)
      inst = rebuild_instance(config, r);
    const auto steps = episode >= 0 ? config.snapshot_steps : std::vector<int>{};
    const ReplayOutcome o = replay_episode(config, *inst, r, steps);
    if (!o.ok()) ++failed;
    std::printf("episode %zu (%s, instance %zu): %s%s\n", e, r.policy.c_str(), r.instance,
                o.ok() ? "reproduced exactly" : "MISMATCH: ", o.ok() ? "" : o.detail.c_str());
    if (episode >= 0) {
      if (out_dir.empty()) out_dir = run_dir + "/replay";
      ensure_directory(out_dir);
      const std::string png = out_dir + "/episode_" + std::to_string(e) + ".png";
      const std::string title = r.policy + ", instance " + std::to_string(r.instance) + " (replayed)";
      if (inst->world->geometry.volumetric())
        draw_snapshots_3d(*inst, o.result.snapshots, title, png, config.episode.belief.occupied_above);
      else
        draw_snapshots(*inst->world, inst->nodes, o.result.snapshots, title, png, config.travel);
      std::printf("wrote %s\n", png.c_str());
    }
  }
  if (failed > 0)
    throw ReplayMismatch(std::to_string(failed) + " of " + std::to_string(last - first) +
                         " episodes did not reproduce");
  std::printf("replay: %zu of %zu episodes reproduced exactly\n", last - first, last - first);
  return 0;
}

int run_oracle_gap_command(const std::string& config_path, const std::string& out_dir,
                           const std::vector<std::string>& sets, int threads, const std::string& split,
                           double time_limit_s) {
  ConfigTree tree = load_config(config_path, sets, threads);
  refuse_split_key(tree, "explore oracle-gap");
  parse_eval_split(split, "--split");
  tree.apply_override("split=" + split);
  const ExperimentConfig config = read_experiment(tree, standard_policies());
  read_train_config(tree);
  tree.check_unknown_keys();
  if (!(time_limit_s >= 0)) throw InputError("--time-limit: must be >= 0 seconds (0 = none)");
  ensure_directory(out_dir);
  OracleGapOptions options;
  options.time_limit_s = time_limit_s;
  std::printf("oracle-gap: %s split, %d instances, T = %d, B = %g, |A| = %d, time limit %g s per instance\n",
              split.c_str(), config.instance_count(), config.episode.horizon, config.episode.budget, config.nodes,
              time_limit_s);
  Progress progress("oracle-gap");
  const auto rows = run_oracle_gap(config, options, std::ref(progress));
  const OracleGapSummary summary = summarize_oracle_gap(rows);
  write_oracle_gap_json(out_dir + "/oracle_gap.json", tree.resolved().dump(), options, rows, summary);
  std::printf("%s\nwrote %s/oracle_gap.json\n", oracle_gap_line(summary).c_str(), out_dir.c_str());
  return 0;
}

int run_train(const std::string& config_path, const std::string& out_dir, const std::string& resume_dir,
              const std::vector<std::string>& sets, int threads) {
  TrainingOptions options;
  options.config_path = config_path;
  options.overrides = sets;
  options.out_dir = resume_dir.empty() ? out_dir : "";
  options.resume_dir = resume_dir;
  options.threads = threads;
  options.on_message = [](const std::string& line) {
    // Iterations are progress (stderr); what was set up and written is the result (stdout).
    std::fprintf(line.rfind("train: iteration ", 0) == 0 ? stderr : stdout, "%s\n", line.c_str());
  };
  train_model(options);
  return 0;
}

/// `explore policies`: the registry, the one list of policy names and kinds that scripts read.
int run_policies(const std::string& kind, bool comma, bool with_hidden) {
  const std::vector<PolicyInfo> registered = standard_policies()->policies();
  if (!kind.empty()) {
    std::string line;
    for (const PolicyInfo& p : registered)
      if (p.kind == kind && (with_hidden || p.in_default_list))
        line += (line.empty() ? "" : comma ? "," : "\n") + p.name;
    if (line.empty()) {
      const bool hidden =
          std::any_of(registered.begin(), registered.end(), [&](const PolicyInfo& p) { return p.kind == kind; });
      throw InputError("policies --kind: no registered policy is of kind '" + kind + "'" +
                       (hidden ? " in the default list (add --all)" : ""));
    }
    std::printf("%s\n", line.c_str());
    return 0;
  }
  for (const PolicyInfo& p : registered)
    std::printf("%-22s %-12s %s%s\n", p.name.c_str(), p.kind.c_str(), p.description.c_str(),
                p.in_default_list ? "" : " (not in the default list)");
  return 0;
}

}  // namespace

int run_command(int argc, char** argv) {
  CLI::App app{"explore: budgeted information gathering (ExpLOre, ICRA 2017) and information-gain heuristics"};
  app.require_subcommand(1);
  // The commit too, so that a study run with a copied binary can say what built it.
  app.set_version_flag("--version", std::string(EXPLORE_VERSION) + " (commit " + build_commit() + ")");

  std::string config_path, out_dir, world_out;
  std::vector<std::string> sets;
  int threads = -1, world_index = 0;

  auto* eval = app.add_subcommand("eval", "evaluate policies on a test set; writes results.json, pictures, report.md");
  eval->add_option("--config", config_path, "YAML configuration (docs/CONFIG.md); defaults if omitted");
  eval->add_option("--out", out_dir, "output directory")->required();
  eval->add_option("--set", sets, "override a config key, e.g. --set budget=1000 --set policies=[random,greedy]");
  eval->add_option("--threads", threads, "worker threads (0 = all cores); same results for any count");
  std::string split = "dev";
  eval->add_option("--split", split,
                   "dev (default: every choice is made here) or test (final numbers, made once); docs/CONFIG.md")
      ->check(CLI::IsMember({"dev", "test"}));
  bool episodes = false;
  eval->add_flag("--episodes", episodes,
                 "also write episodes.jsonl (every episode's world, nodes, path, rewards, costs) and the episode "
                 "viewer of report.html");
  bool no_html = false;
  eval->add_flag("--no-html", no_html, "do not write report.html (docs/REPORT.md)");
  std::string test_log;
  eval->add_option("--test-log", test_log,
                   "--split test: the log of test evaluations (default: test_looks.jsonl beside the output directory)");

  std::string run_dir, replay_out;
  int replay_episode_index = -1;
  auto* replay =
      app.add_subcommand("replay", "re-run the episodes of an explore eval --episodes run and check them exactly");
  replay->add_option("--run", run_dir, "the eval output directory (results.json, episodes.jsonl)")->required();
  replay->add_option("--episode", replay_episode_index,
                     "only this episode (0-based line of episodes.jsonl); also renders its snapshots");
  replay->add_option("--out", replay_out, "where the snapshots go (default RUN/replay)");
  bool replay_html = false;
  replay->add_flag("--html", replay_html,
                   "(re)write RUN/report.html with the viewer of every episode (docs/REPORT.md)");
  replay->add_option("--threads", threads, "worker threads for --html (0 = all cores); the same files for any count");

  std::string resume_dir;
  auto* train = app.add_subcommand(
      "train", "train ExpLOre by imitating the clairvoyant oracle; writes model.bin, dataset.bin, training.json");
  train->add_option("--config", config_path, "YAML configuration (docs/CONFIG.md, docs/LEARNING.md)");
  train->add_option("--out", out_dir, "output directory of a new run");
  train->add_option("--resume", resume_dir, "continue the interrupted run in this directory");
  train->add_option("--set", sets, "override a config key");
  train->add_option("--threads", threads, "worker threads (0 = all cores); same model for any count");

  double gap_time_limit = 30.0;
  auto* gap = app.add_subcommand(
      "oracle-gap", "the clairvoyant oracle against the exact optimum on small instances; writes oracle_gap.json");
  gap->add_option("--config", config_path,
                  "YAML configuration; set nodes and horizon small (e.g. --set nodes=30 --set horizon=6)");
  gap->add_option("--out", out_dir, "output directory")->required();
  gap->add_option("--set", sets, "override a config key");
  gap->add_option("--threads", threads, "worker threads (0 = all cores); the same plans for any count");
  gap->add_option("--split", split, "dev (default) or test")->check(CLI::IsMember({"dev", "test"}));
  gap->add_option("--time-limit", gap_time_limit,
                  "seconds per instance for the exact search (default 30; 0 = none); a cut-short instance is marked "
                  "not proven optimal");

  std::string list_kind;
  bool list_comma = false;
  auto* policies = app.add_subcommand("policies", "list the registered policies: name, kind, what it is");
  policies->add_option("--kind", list_kind,
                       "only this kind (heuristic, baseline, clairvoyant, yardstick, learned), names only");
  policies->add_flag("--comma", list_comma, "with --kind: the names on one line, comma separated (for scripts)");
  bool list_all = false;
  policies->add_flag("--all", list_all,
                     "with --kind: also the policies left out of the default `policies` list (e.g. unknown_count)");

  auto* world = app.add_subcommand("world", "world utilities");
  world->require_subcommand(1);
  auto* exportc =
      world->add_subcommand("export", "write a ground-truth world: 2D as PGM + map_server YAML, 3D as .ply or .bt");
  exportc->add_option("--config", config_path, "YAML configuration");
  exportc->add_option("--set", sets, "override a config key");
  exportc->add_option("--index", world_index, "which world (0-based) of the configuration");
  exportc
      ->add_option("--out", world_out, "output path: .yaml for 2D (the .pgm is written beside it), .ply or .bt for 3D")
      ->required();
  int draw_count = 3;
  auto* drawc = world->add_subcommand("draw", "draw 2D ground-truth worlds side by side at one scale (PNG)");
  drawc->add_option("--config", config_path, "YAML configuration");
  drawc->add_option("--set", sets, "override a config key");
  drawc->add_option("--first", world_index, "the first world drawn (0-based; default 0)");
  drawc->add_option("--count", draw_count, "how many worlds (default 3)");
  drawc->add_option("--out", world_out, "output .png")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "error: %s (see explore --help)\n", e.what());
    return 2;
  }
  try {
    if (eval->parsed()) return run_eval(config_path, out_dir, sets, threads, episodes, !no_html, split, test_log);
    if (replay->parsed()) return run_replay(run_dir, replay_episode_index, replay_out, replay_html, threads);
    if (gap->parsed()) return run_oracle_gap_command(config_path, out_dir, sets, threads, split, gap_time_limit);
    if (train->parsed()) return run_train(config_path, out_dir, resume_dir, sets, threads);
    if (policies->parsed()) return run_policies(list_kind, list_comma, list_all);
    if (exportc->parsed()) return run_world_export(config_path, sets, world_index, world_out);
    if (drawc->parsed()) return run_world_draw(config_path, sets, world_index, draw_count, world_out);
  } catch (const InputError& e) {
    // Every rank reads the same input, so rank 0's line speaks for all (mpirun then ends the job).
    if (Cluster::root()) std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const ReplayMismatch& e) {
    std::fprintf(stderr, "error: replay: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: internal: %s\n", e.what());
    return 1;
  }
  return 0;
}

/// Under mpirun every rank runs the same command on the same configuration; the work units are shared
/// (core/cluster.h) and only rank 0 prints and writes files.
int main(int argc, char** argv) {
  Cluster::init(argc, argv);
  if (!Cluster::root()) {  // quiet ranks: rank 0 speaks for the job
    std::fflush(stdout);
    if (!std::freopen("/dev/null", "w", stdout)) return 1;
  }
  const int status = run_command(argc, argv);
  Cluster::finalize();
  return status;
}
