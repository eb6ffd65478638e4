#include "explore/eval/episodes.h"

#include <fstream>
#include <stdexcept>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "explore/error.h"
#include "explore/core/files.h"
#include "explore/eval/prior_pool.h"
#include "explore/learn/trainer.h"
#include "explore/policy/policy.h"

namespace explore {

namespace {

nlohmann::json pose_json(const Pose& p, bool volumetric) {
  if (!volumetric) return {p.x, p.y, p.heading};
  return {p.x, p.y, p.z, p.heading, p.pitch, p.roll};
}

/// An integer field within T's range. nlohmann's get<int>() of a float or of an out-of-range number is
/// undefined behaviour (UBSan: "-9.2e+19 is outside the range of representable values", found by
/// fuzz/fuzz_episodes.cpp); the file always holds plain integers here.
template <class T>
T integer(const nlohmann::json& j, const char* what) {
  if (j.is_number_unsigned()) {
    const auto v = j.get<std::uint64_t>();
    if (v <= static_cast<std::uint64_t>(std::numeric_limits<T>::max())) return static_cast<T>(v);
  } else if (j.is_number_integer()) {
    const auto v = j.get<std::int64_t>();
    if (std::numeric_limits<T>::is_signed ? v >= static_cast<std::int64_t>(std::numeric_limits<T>::min()) &&
                                                v <= static_cast<std::int64_t>(std::numeric_limits<T>::max())
                                          : v >= 0)
      return static_cast<T>(v);
  }
  throw InputError(std::string(what) + " must be an integer in range, not " +
                   j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace).substr(0, 40));
}

Pose pose_from_json(const nlohmann::json& j) {
  Pose p;
  const auto v = j.get<std::vector<double>>();
  if (v.size() == 3) {
    p.x = v[0], p.y = v[1], p.heading = v[2];
  } else if (v.size() == 6) {
    p.x = v[0], p.y = v[1], p.z = v[2], p.heading = v[3], p.pitch = v[4], p.roll = v[5];
  } else {
    throw InputError("a node pose must have 3 (2D) or 6 (3D) numbers");
  }
  return p;
}

bool same_pose(const Pose& a, const Pose& b) {
  return a.x == b.x && a.y == b.y && a.z == b.z && a.heading == b.heading && a.pitch == b.pitch && a.roll == b.roll;
}

}  // namespace

void write_episodes_jsonl(const Evaluation& eval, const ExperimentConfig& c, const std::string& path) {
  const bool volumetric = c.world.volumetric();
  std::ostringstream out;
  for (std::size_t i = 0; i < eval.instances.size(); ++i) {
    const InstanceRecord& inst = eval.instances[i];
    nlohmann::json world = {{"index", inst.world}, {"kind", c.world.kind_name()}};
    if (c.world.from_files())
      world["file"] = c.world.files[inst.world];
    else
      world["generator"] = c.world.generator.draw(world_seed(c, inst.world)).name(),
      world["seed"] = world_seed(c, inst.world);
    world["source"] = inst.label.substr(0, inst.label.rfind(" / node set "));
    nlohmann::json nodes = nlohmann::json::array(), frames = nlohmann::json::array();
    for (const Pose& p : inst.nodes) {
      nodes.push_back(pose_json(p, volumetric));
      frames.push_back(p.frame);
    }
    for (const PolicyEvaluation& pe : eval.policies) {
      nlohmann::json j;
      j["instance"] = i;
      j["policy"] = pe.name;
      j["seed"] = pe.seeds[i];
      j["world"] = world;
      j["node_set"] = inst.node_set;
      j["dims"] = volumetric ? 3 : 2;
      j["nodes"] = nodes;
      if (c.world.nodes_are_frames()) j["frames"] = frames;
      j["path"] = pe.paths[i];
      nlohmann::json poses = nlohmann::json::array();
      for (int n : pe.paths[i]) poses.push_back(pose_json(inst.nodes[n], volumetric));
      j["path_poses"] = poses;
      if (!pe.routes[i].empty()) {  // travel.known: belief: each step's route as driven, replanning included
        nlohmann::json routes = nlohmann::json::array();
        for (const auto& route : pe.routes[i]) {
          nlohmann::json line = nlohmann::json::array();
          for (const Pose& p : route) line.push_back(pose_json(p, volumetric));
          routes.push_back(std::move(line));
        }
        j["routes"] = std::move(routes);
      }
      const auto& cum = pe.episodes[i];
      j["step_reward"] = pe.steps[i];
      j["cumulative_reward"] = cum;
      j["cumulative_cost"] = pe.costs[i];
      j["coverable"] = inst.coverable;
      j["objects"] = inst.objects;
      j["final"] = cum.empty() ? 0.0 : cum.back();
      j["stranded"] = pe.stranded[i] != 0;  // the robot stopped on its way (travel.known: belief)
      if (!pe.diagnostics[i].empty()) {
        nlohmann::json d = nlohmann::json::object();
        for (const auto& [name, values] : pe.diagnostics[i]) d[name] = values;
        j["diagnostics"] = d;  // per decision, e.g. the hallucinating oracle's effective sample size "ess"
      }
      out << j.dump() << "\n";  // nlohmann writes doubles in the shortest form that reads back exactly
    }
  }
  write_file_atomic(path, out.str());
}

std::vector<EpisodeRecord> read_episodes_jsonl(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open (write it with explore eval --episodes)");
  std::vector<EpisodeRecord> out;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    const std::string where = path + ":" + std::to_string(number);
    try {
      const auto j = nlohmann::json::parse(line);
      EpisodeRecord r;
      r.instance = integer<std::size_t>(j.at("instance"), "instance");
      r.policy = j.at("policy").get<std::string>();
      r.seed = integer<std::uint64_t>(j.at("seed"), "seed");
      r.world = integer<std::size_t>(j.at("world").at("index"), "world.index");
      r.node_set = integer<std::size_t>(j.at("node_set"), "node_set");
      const auto& frames = j.contains("frames") ? j.at("frames") : nlohmann::json::array();
      for (std::size_t n = 0; n < j.at("nodes").size(); ++n) {
        Pose p = pose_from_json(j.at("nodes")[n]);
        if (n < frames.size()) p.frame = integer<int>(frames[n], "frames");
        r.nodes.push_back(p);
      }
      if (!j.at("path").is_array()) throw InputError("path must be a list of node indices");
      for (const auto& n : j.at("path")) r.path.push_back(integer<int>(n, "path"));
      r.step_reward = j.at("step_reward").get<std::vector<double>>();
      r.cumulative_reward = j.at("cumulative_reward").get<std::vector<double>>();
      r.cumulative_cost = j.at("cumulative_cost").get<std::vector<double>>();
      r.coverable = integer<std::size_t>(j.at("coverable"), "coverable");
      for (int n : r.path)
        if (n < 0 || n >= static_cast<int>(r.nodes.size()))
          throw InputError("path refers to a node that is not listed");
      out.push_back(std::move(r));
    } catch (const nlohmann::json::exception& e) {
      throw InputError(where + ": malformed episode (" + std::string(e.what()).substr(0, 100) + ")");
    } catch (const InputError& e) {
      throw InputError(where + ": " + e.what());
    }
  }
  if (out.empty()) throw InputError(path + ": no episodes");
  return out;
}

ExperimentConfig read_results_config(const std::string& results_path, std::shared_ptr<const PolicyRegistry> registry) {
  std::ifstream in(results_path);
  if (!in) throw InputError(results_path + ": not found (replay needs the directory of an explore eval run)");
  nlohmann::json results;
  try {
    in >> results;
  } catch (const nlohmann::json::exception&) {
    throw InputError(results_path + ": not valid JSON");
  }
  if (!results.contains("config")) throw InputError(results_path + ": has no config");
  ConfigTree tree = ConfigTree::from_string(results["config"].dump(), results_path);
  ExperimentConfig config = read_experiment(tree, std::move(registry));
  read_train_config(tree);
  accept_legacy_generator_keys(tree, config);  // runs of older builds
  tree.check_unknown_keys();
  return config;
}

std::shared_ptr<const ProblemInstance> rebuild_instance(const ExperimentConfig& c, const EpisodeRecord& r) {
  if (r.world >= static_cast<std::size_t>(c.world_count()) || r.node_set >= static_cast<std::size_t>(c.node_sets))
    throw InputError("episode of instance " + std::to_string(r.instance) + ": world " + std::to_string(r.world) +
                     " / node set " + std::to_string(r.node_set) + " is not part of the run's configuration");
  auto world = std::make_shared<const World>(build_world(c, r.world));
  return std::make_shared<const ProblemInstance>(build_eval_instance(c, world, r.world, r.node_set));
}

ReplayOutcome replay_episode(const ExperimentConfig& c, const ProblemInstance& instance, const EpisodeRecord& r,
                             const std::vector<int>& snapshot_steps, EpisodeObserver* observer) {
  ReplayOutcome o;
  o.nodes_match = instance.nodes.size() == r.nodes.size();
  for (std::size_t n = 0; o.nodes_match && n < r.nodes.size(); ++n)
    if (!same_pose(instance.nodes[n], r.nodes[n])) {
      o.nodes_match = false;
      o.detail = "node " + std::to_string(n) + " differs from the recorded pose";
    }
  if (!o.nodes_match && o.detail.empty()) o.detail = "the node set has a different size";
  if (!c.policy_registry) throw std::logic_error("replay_episode: the configuration has no policy registry");
  // The hallucinating oracle's pool is rebuilt for this world's grid: the same seeds, the same worlds.
  auto policy = c.policy_registry->make(r.policy, r.policy == "hallucinating_oracle"
                                          ? [&] {
                                              ExperimentConfig one = c;
                                              one.policies = {r.policy};
                                              return policy_settings_for(one, {instance.world});
                                            }()
                                          : c.policy);
  o.result = run_episode(instance, *policy, c.episode, r.seed, snapshot_steps, observer);
  o.path_match = o.result.path == r.path;
  o.rewards_match = o.result.cumulative_reward == r.cumulative_reward && o.result.step_reward == r.step_reward;
  o.costs_match = o.result.cumulative_cost == r.cumulative_cost;
  if (o.detail.empty()) {
    if (!o.path_match)
      o.detail = "the path differs";
    else if (!o.rewards_match)
      o.detail = "the rewards differ";
    else if (!o.costs_match)
      o.detail = "the costs differ";
  }
  return o;
}

}  // namespace explore
