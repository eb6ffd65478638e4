#include "explore/experiment/experiment.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "explore/error.h"
#include "explore/geometry.h"
#include "explore/experiment/generator_config.h"
#include "explore/policy/frontier.h"

namespace explore {
namespace {

/// A relative path names a file beside the config when it does not exist from the working directory,
/// as a user writing the config would expect. (error_code forms: a name the file system refuses, e.g.
/// one too long, is simply not found here.)
std::string relative_to_config(const ConfigTree& t, const std::string& path) {
  const auto base = std::filesystem::path(t.origin()).parent_path();
  std::error_code ec;
  if (std::filesystem::path(path).is_relative() && !std::filesystem::exists(path, ec) &&
      std::filesystem::exists(base / path, ec))
    return (base / path).string();
  return path;
}

/// Reads the world source: exactly one of world.generator (default) and the file sources' world.NAME.
void read_world_source(ConfigTree& t, ExperimentConfig& c) {
  auto& w = c.world;
  std::string exclusive = "world.generator";
  int given = t.has("world.generator") || t.has("world.generators");
  for (const WorldSourceKind& kind : world_source_kinds()) {
    exclusive += ", world." + kind.name;
    if (t.has("world." + kind.name)) ++given, w.files_kind = &kind;
  }
  if (given > 1) throw InputError(t.origin() + ": " + exclusive + " are exclusive; give one world source");
  if (!w.from_files()) {
    read_generators(t, w.generator);
    c.worlds = t.get_int("eval.worlds", c.worlds);
    if (c.worlds < 1) throw InputError(t.where("eval.worlds") + " must be at least 1");
    return;
  }
  const std::string key = "world." + w.files_kind->name;
  w.files = t.get_strings(key, {});
  if (w.files.empty()) throw InputError(t.where(key) + " must list at least one file");
  for (auto& m : w.files) m = relative_to_config(t, m);
  if (t.has("eval.worlds"))
    throw InputError(t.where("eval.worlds") + " applies to generated worlds; with " + key +
                     " every entry is one world");
  t.mark_used("eval.worlds");
  try {
    w.params = w.files_kind->read(t);
  } catch (const InputError& e) {
    throw with_origin(t, e);
  }
}

/// sensor.type defaults to the world's kind of sensor: the laser in 2D, the depth camera in 3D.
void read_sensor(ConfigTree& t, ExperimentConfig& c) {
  const bool volumetric = c.world.volumetric();
  const std::string type = t.get_string("sensor.type", volumetric ? "depth_camera" : "laser");
  if (type != "laser" && type != "depth_camera")
    throw InputError(t.where("sensor.type") + " must be laser or depth_camera");
  if ((type == "depth_camera") != volumetric)
    throw InputError(t.where("sensor.type") + " " + type + " does not fit a " + (volumetric ? "3D" : "2D") +
                     " world (use " + (volumetric ? "depth_camera" : "laser") + ")");
  try {
    if (!volumetric) {
      c.sensor.kind = SensorKind::Laser;
      auto& l = c.sensor.laser;
      l.fov_deg = t.get_double("sensor.fov_deg", l.fov_deg);
      l.rays = t.get_int("sensor.rays", l.rays);
      l.range = t.get_double("sensor.range", l.range);
      validate(l, "sensor.");
      return;
    }
    c.sensor.kind = SensorKind::DepthCamera;
    const bool recorded = c.world.nodes_are_frames();  // a recording has its own intrinsics
    if (recorded)
      for (const char* k : {"sensor.camera.width", "sensor.camera.height", "sensor.camera.fx", "sensor.camera.fy",
                            "sensor.camera.cx", "sensor.camera.cy"})
        if (t.has(k))
          throw InputError(t.where(k) + " does not apply to world." + c.world.name() +
                           ": the recording's intrinsics are world.camera.*");
    auto& cam = c.sensor.camera;
    if (!recorded) read_camera_intrinsics(t, "sensor.camera.", cam);  // else world.camera.*
    cam.min_range = t.get_double("sensor.camera.min_range", cam.min_range);
    cam.max_range = t.get_double("sensor.camera.max_range", cam.max_range);
    cam.stride = t.get_int("sensor.camera.stride", cam.stride);
    validate(cam, "sensor.camera.");
    if (c.world.from_files() && c.world.files_kind->check_sensor)
      c.world.files_kind->check_sensor(*c.world.params, c.sensor);
  } catch (const InputError& e) {
    throw with_origin(t, e);
  }
}

/// Throws if any views.* key is given: `why` says why they do not apply.
void refuse_view_keys(ConfigTree& t, const std::string& why) {
  for (const char* k :
       {"views.placement", "views.radius_min", "views.radius_max", "views.height_min", "views.height_max",
        "views.aim_jitter_deg", "views.clearance", "views.pitch_min_deg", "views.pitch_max_deg"})
    if (t.has(k)) throw InputError(t.where(k) + " " + why);
}

void read_start_and_views(ConfigTree& t, ExperimentConfig& c) {
  const bool volumetric = c.world.volumetric();
  if (c.world.nodes_are_frames()) {
    const std::string why = "does not apply to world." + c.world.name() + " (nodes are recorded frames)";
    if (t.has("start")) throw InputError(t.where("start") + " " + why);
    refuse_view_keys(t, why);
    return;
  }
  if (t.has("start")) {
    const auto s = t.get_doubles("start", {});
    if (!volumetric) {
      if (s.size() != 3) throw InputError(t.where("start") + " must be [x, y, heading_deg]");
      c.start = Pose{s[0], s[1], s[2] * kPi / 180.0};
    } else {
      if (s.size() != 5) throw InputError(t.where("start") + " must be [x, y, z, heading_deg, pitch_deg] in 3D");
      c.start = Pose{s[0], s[1], s[3] * kPi / 180.0, s[2], s[4] * kPi / 180.0};
    }
  } else {
    t.mark_used("start");
  }
  if (!volumetric) {
    refuse_view_keys(t, "applies to 3D worlds only");
    return;
  }
  auto& v = c.views;
  const std::string placement = t.get_string("views.placement", view_placement_name(v.placement));
  if (placement == "ring")
    v.placement = ViewPlacement::Ring;
  else if (placement == "free_space")
    v.placement = ViewPlacement::FreeSpace;
  else
    throw InputError(t.where("views.placement") + " must be ring or free_space, got '" + placement + "'");
  // The other placement's keys would be ignored: refused instead.
  const bool ring = v.placement == ViewPlacement::Ring;
  for (const char* k : ring ? std::vector<const char*>{"views.clearance", "views.pitch_min_deg", "views.pitch_max_deg"}
                            : std::vector<const char*>{"views.radius_min", "views.radius_max", "views.aim_jitter_deg"})
    if (t.has(k)) throw InputError(t.where(k) + " does not apply to views.placement: " + placement);
  if (ring) {
    v.radius_min = t.get_double("views.radius_min", v.radius_min);
    v.radius_max = t.get_double("views.radius_max", v.radius_max);
    v.aim_jitter_deg = t.get_double("views.aim_jitter_deg", v.aim_jitter_deg);
  } else {
    v.clearance = t.get_double("views.clearance", v.clearance);
    v.pitch_min_deg = t.get_double("views.pitch_min_deg", v.pitch_min_deg);
    v.pitch_max_deg = t.get_double("views.pitch_max_deg", v.pitch_max_deg);
  }
  v.height_min = t.get_double("views.height_min", v.height_min);
  v.height_max = t.get_double("views.height_max", v.height_max);
  try {
    validate(v, "views.");
  } catch (const InputError& e) {
    throw with_origin(t, e);
  }
}

/// frontier.*: the frontier baselines' settings.
void read_frontier(ConfigTree& t, ExperimentConfig& c) {
  auto& f = c.policy.frontier;
  f.potential_scale = t.get_double("frontier.potential_scale", f.potential_scale);
  f.gain_scale = t.get_double("frontier.gain_scale", f.gain_scale);
  f.min_size = t.get_double("frontier.min_size", f.min_size);
  const std::string goal = t.get_string("frontier.goal", f.goal_closest ? "closest" : "centroid");
  if (goal != "centroid" && goal != "closest")
    throw InputError(t.where("frontier.goal") + " must be 'centroid' or 'closest', not '" + goal + "'");
  f.goal_closest = goal == "closest";
  try {
    validate(f, "frontier.");
  } catch (const InputError& e) {
    throw with_origin(t, e);
  }
}

/// hallucinating_oracle.* and the prior it averages over.
void read_hallucination(ConfigTree& t, ExperimentConfig& c) {
  auto& h = c.policy.hallucination;
  const std::string posterior = t.get_string("hallucinating_oracle.posterior", posterior_name(h.posterior));
  if (!parse_posterior(posterior, h.posterior))
    throw InputError(t.where("hallucinating_oracle.posterior") + " must be 'reweight' or 'composite', not '" +
                     posterior + "'");
  h.pool_size = t.get_int("hallucinating_oracle.pool_size", h.pool_size);
  if (h.pool_size < 1 || h.pool_size > 4096)
    throw InputError(t.where("hallucinating_oracle.pool_size") + " must be in [1, 4096]");
  h.epsilon = t.get_double("hallucinating_oracle.epsilon", h.epsilon);
  if (!(h.epsilon > 0 && h.epsilon < 0.5))
    throw InputError(t.where("hallucinating_oracle.epsilon") + " must be in (0, 0.5): a per-cell error probability");
  const std::string likelihood =
      t.get_string("hallucinating_oracle.likelihood", h.unique_cells ? "unique_cells" : "per_ray");
  if (likelihood != "per_ray" && likelihood != "unique_cells")
    throw InputError(t.where("hallucinating_oracle.likelihood") + " must be 'per_ray' or 'unique_cells', not '" +
                     likelihood + "'");
  h.unique_cells = likelihood == "unique_cells";
  h.temperature = t.get_double("hallucinating_oracle.temperature", h.temperature);
  if (!(h.temperature > 0 && std::isfinite(h.temperature)))
    throw InputError(t.where("hallucinating_oracle.temperature") +
                     " must be a positive number (1 = the plain likelihood)");
  h.top_k = t.get_int("hallucinating_oracle.top_k", h.top_k);
  if (h.top_k < 0) throw InputError(t.where("hallucinating_oracle.top_k") + " must be >= 0 (0 = every pool world)");
  h.threads = t.get_int("hallucinating_oracle.threads", h.threads);
  if (h.threads < 0) throw InputError(t.where("hallucinating_oracle.threads") + " must be >= 0 (0 = all cores)");
  auto& p = c.prior;
  c.policy.oracle.replan = t.get_bool("train.oracle_replan", c.policy.oracle.replan);  // the labels' roll-out
  p.file = t.get_string("hallucinating_oracle.prior", "");
  if (!p.file.empty()) {
    p.file = relative_to_config(t, p.file);
    std::error_code ec;
    if (!std::filesystem::is_regular_file(p.file, ec))  // (a device or a directory would never parse)
      throw InputError(t.where("hallucinating_oracle.prior") + " names " + p.file +
                       ", which is not a readable config file");
    ConfigTree prior = ConfigTree::from_file(p.file);
    if (!prior.has("world.generator") && !prior.has("world.generators"))
      throw InputError(t.where("hallucinating_oracle.prior") + " names " + p.file +
                       ", which has no world.generator: the prior is a generator's distribution");
    read_generators(prior, p.generator);
    if (p.generator.volumetric() != c.world.volumetric())
      throw InputError(t.where("hallucinating_oracle.prior") + " is a " + (p.generator.volumetric() ? "3D" : "2D") +
                       " generator for a " + (c.world.volumetric() ? "3D" : "2D") + " evaluation");
    p.available = true;
  } else if (!c.world.from_files()) {
    p.generator = c.world.generator;
    p.available = true;
  }
  const bool wanted = std::find(c.policies.begin(), c.policies.end(), "hallucinating_oracle") != c.policies.end();
  if (wanted && !p.available)
    throw InputError(
        t.where("hallucinating_oracle.prior") + " is needed with " + c.world.name() +
        " worlds: name the training config whose world.generator is the prior (e.g. configs/real2d_train.yaml)");
  if (wanted && c.world.nodes_are_frames())
    throw InputError(t.origin() + ": hallucinating_oracle does not apply to world." + c.world.name() +
                     " (its nodes are recorded frames, "
                     "which a prior world cannot replay)");
}

}  // namespace

void accept_legacy_generator_keys(ConfigTree& tree, const ExperimentConfig& config) {
  auto selected = [&](const std::string& name) {
    if (config.world.from_files()) return false;
    for (const auto& g : config.world.generator.generators)
      if (g.name() == name) return true;
    return false;
  };
  for (const GeneratorKind& kind : generator_kinds())
    if (!selected(kind.name))
      for (const std::string& key : GeneratorConfig(kind.name).keys()) tree.mark_used("world." + kind.name + "." + key);
}

void refuse_split_key(const ConfigTree& tree, const std::string& command) {
  if (tree.has("split"))
    throw InputError(tree.where("split") + ": the split is chosen with " + command +
                     (command == "explore eval" ? " --split dev|test" : " (training has its own train stream)") +
                     ", not in a config or --set");
}

void read_oracle_planner(ConfigTree& t, OracleConfig& oracle, const std::string& prefix) {
  const std::string exponents = prefix + ".exponents", local_search = prefix + ".local_search";
  oracle.exponents = t.get_doubles(exponents, oracle.exponents);
  if (oracle.exponents.empty() || oracle.exponents.size() > 16)
    throw InputError(t.where(exponents) + " must list 1 to 16 exponents of the GCB ratio gain / cost^r");
  for (double r : oracle.exponents)
    if (!(r >= 0 && r <= 4))
      throw InputError(t.where(exponents) + " must hold numbers in [0, 4] (1 = GCB, 0 = gain alone)");
  const std::string ls = t.get_string(local_search, local_search_name(oracle.local_search));
  if (!parse_local_search(ls, oracle.local_search))
    throw InputError(t.where(local_search) + " must be 'none', 'best' or 'each', not '" + ls + "'");
}

ExperimentConfig read_experiment(ConfigTree& t, std::shared_ptr<const PolicyRegistry> registry) {
  if (!registry) throw std::logic_error("read_experiment: no policy registry");
  ExperimentConfig c;
  c.policy_registry = std::move(registry);
  c.seed = t.get_uint64("seed", c.seed);
  // Recorded only when given (explore eval always gives it), so training configs carry no split.
  if (t.has("split")) c.split = parse_eval_split(t.get_string("split", stream_name(c.split)), t.where("split"));
  t.mark_used("split");
  c.episode.budget = t.get_double("budget", c.episode.budget);
  c.episode.horizon = t.get_int("horizon", c.episode.horizon);
  c.nodes = t.get_int("nodes", c.nodes);
  if (c.nodes < 2) throw InputError(t.where("nodes") + " must be at least 2 (the start and one more node)");
  if (c.nodes > 200000) throw InputError(t.where("nodes") + " must be at most 200000");
  c.threads = t.get_int("threads", c.threads);
  if (c.threads < 0) throw InputError(t.where("threads") + " must be >= 0 (0 = all cores)");
  auto read_lambda = [&t](const std::string& key, double fallback) {
    const double l = t.get_double(key, fallback);
    if (!(l >= 0) || std::isinf(l)) throw InputError(t.where(key) + " must be a finite number >= 0");
    return l;
  };
  c.policy.lambda = read_lambda("lambda", c.policy.lambda);
  for (int m = 0; m < kMetricCount; ++m) {  // lambdas.NAME: a heuristic's own λ (any other name is an unknown key)
    const std::string key = std::string("lambdas.") + metric_name(m);
    if (t.has(key)) c.policy.heuristic_lambda[metric_name(m)] = read_lambda(key, c.policy.lambda);
  }
  read_oracle_planner(t, c.policy.oracle);
  c.policies = t.get_strings("policies", PolicyRegistry::default_names());
  if (c.policies.empty()) throw InputError(t.where("policies") + " must name at least one policy");
  for (const auto& p : c.policies) {
    try {
      c.policy_registry->check(p);
    } catch (const InputError& e) {
      throw with_origin(t, e);
    }
  }
  auto& b = c.episode.belief;
  b.prior = t.get_double("belief.prior", b.prior);
  b.hit = t.get_double("belief.hit", b.hit);
  b.miss = t.get_double("belief.miss", b.miss);
  b.clamp_min = t.get_double("belief.clamp_min", b.clamp_min);
  b.clamp_max = t.get_double("belief.clamp_max", b.clamp_max);
  b.free_below = t.get_double("belief.free_below", b.free_below);
  b.occupied_above = t.get_double("belief.occupied_above", b.occupied_above);
  b.proximity_depth = t.get_int("belief.proximity_depth", b.proximity_depth);
  b.per_ray_updates = t.get_bool("belief.per_ray_updates", b.per_ray_updates);
  try {
    validate(c.episode);
  } catch (const InputError& e) {
    throw with_origin(t, e);
  }

  read_world_source(t, c);
  // A robot drives around the walls of a real map or scan: geodesic by default for imported worlds.
  // Generated worlds keep the paper's straight lines (WorldSourceKind::imported).
  const bool imported = c.world.imported();
  try {
    c.travel = parse_travel_cost(
        t.get_string("travel.cost", travel_cost_name(imported ? TravelCost::Geodesic : TravelCost::Euclidean)),
        "travel.cost");
    // A robot in a building it does not know drives on its own map: belief by default on imported 2D
    // maps and generated buildings when travel is geodesic; the paper's worlds keep the truth.
    const bool building = c.world.from_files() ? imported && !c.world.volumetric() : c.world.generator.buildings();
    const bool on_belief = building && c.travel == TravelCost::Geodesic;
    c.episode.travel_known =
        parse_travel_known(t.get_string("travel.known", on_belief ? "belief" : "truth"), "travel.known");
    c.episode.travel_inflation = t.get_double("travel.inflation", c.episode.travel_inflation);
    validate(c.episode);  // again, now with the travel keys
  } catch (const InputError& e) {
    throw with_origin(t, e);
  }
  if (c.episode.travel_known == TravelKnown::Belief && c.travel != TravelCost::Geodesic)
    throw InputError(t.where("travel.known") +
                     ": belief plans geodesic routes on the robot's belief; it needs "
                     "travel.cost: geodesic, not " +
                     travel_cost_name(c.travel));
  if (c.episode.travel_inflation > 0 && c.travel != TravelCost::Geodesic)
    throw InputError(t.where("travel.inflation") +
                     ": the robot's footprint shapes geodesic routes; it needs travel.cost: geodesic, not " +
                     travel_cost_name(c.travel));
  if (c.episode.travel_inflation > 0 && c.world.volumetric())
    throw InputError(t.where("travel.inflation") +
                     ": a footprint is supported on 2D maps only (3D nodes are camera "
                     "views, not poses a robot stands at)");
  // Its hallucinated worlds keep the instance's node-to-node table, the true floor plan's: planning on
  // it while the robot drives on its belief would leak the floor plan into a non-clairvoyant yardstick.
  if (c.episode.travel_known == TravelKnown::Belief &&
      std::find(c.policies.begin(), c.policies.end(), "hallucinating_oracle") != c.policies.end())
    throw InputError(t.where("travel.known") +
                     ": belief is not supported with hallucinating_oracle, which plans its "
                     "routes on the true floor plan; drop it from policies or use travel.known: truth (belief is the "
                     "default with geodesic travel on imported maps and generated buildings)");
  read_sensor(t, c);
  read_start_and_views(t, c);
  c.node_sets = t.get_int("eval.node_sets", c.node_sets);
  if (c.node_sets < 1) throw InputError(t.where("eval.node_sets") + " must be at least 1");
  // instance_count() multiplies in int: bound the product first (100000 x 100000 overflowed; UBSan in
  // fuzz/fuzz_config.cpp). A million instances is far beyond any evaluation this tool runs.
  constexpr long long kMaxInstances = 1000000;
  const long long instances = static_cast<long long>(c.world_count()) * c.node_sets;
  if (instances > kMaxInstances)
    throw InputError(
        t.where("eval.node_sets") + " times " + (c.world.from_files() ? "the world files" : "eval.worlds") + " gives " +
        std::to_string(instances) + " instances; at most " + std::to_string(kMaxInstances) + " are supported");
  // Default snapshots: 7, 15 and 30 as in the paper's Fig. 2, clipped to the horizon, which is always
  // drawn last. Steps given explicitly must lie within the horizon.
  std::vector<int> default_steps;
  for (int s : c.snapshot_steps)
    if (s < c.episode.horizon) default_steps.push_back(s);
  default_steps.push_back(c.episode.horizon);
  c.snapshot_steps = t.get_ints("eval.snapshot_steps", default_steps);
  for (int s : c.snapshot_steps)
    if (s < 0 || s > c.episode.horizon)
      throw InputError(t.where("eval.snapshot_steps") + " entries must be in [0, horizon]");
  c.snapshot_instance = t.get_int("eval.snapshot_instance", c.snapshot_instance);
  if (c.snapshot_instance < 0 || c.snapshot_instance >= c.instance_count())
    throw InputError(t.where("eval.snapshot_instance") + " must be in [0, worlds x node_sets)");
  read_hallucination(t, c);
  read_frontier(t, c);
  // The online planner's policy (include/explore/planner.h); recorded only when given, so that the
  // resolved configuration of a run without it stays as it was.
  if (t.has("planner.policy")) {
    c.planner_policy = t.get_string("planner.policy", "");
    try {
      c.policy_registry->check(c.planner_policy);
    } catch (const InputError& e) {
      throw InputError(t.where("planner.policy") + ": " + e.what());
    }
  }
  return c;
}

}  // namespace explore
