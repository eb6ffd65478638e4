#include "explore/config/experiment.h"

#include <cmath>
#include <filesystem>
#include <limits>

#include "explore/core/error.h"

namespace explore {
namespace {

constexpr double kPi = 3.14159265358979323846;

void read_generator(ConfigTree& t, GeneratorConfig& g) {
  g.name = t.get_string("world.generator", g.name);
  g.width = t.get_int("world.width", g.width);
  g.height = t.get_int("world.height", g.height);
  g.resolution = t.get_double("world.resolution", g.resolution);
  auto& pl = g.parallel_lines;
  pl.length_min_frac = t.get_double("world.parallel_lines.length_min_frac", pl.length_min_frac);
  pl.length_max_frac = t.get_double("world.parallel_lines.length_max_frac", pl.length_max_frac);
  pl.gap_min_frac = t.get_double("world.parallel_lines.gap_min_frac", pl.gap_min_frac);
  pl.gap_max_frac = t.get_double("world.parallel_lines.gap_max_frac", pl.gap_max_frac);
  pl.scale_min = t.get_double("world.parallel_lines.scale_min", pl.scale_min);
  pl.scale_max = t.get_double("world.parallel_lines.scale_max", pl.scale_max);
  pl.shear_max = t.get_double("world.parallel_lines.shear_max", pl.shear_max);
  pl.thickness = t.get_double("world.parallel_lines.thickness", pl.thickness);
  auto& pb = g.periphery_blocks;
  pb.count_min = t.get_int("world.periphery_blocks.count_min", pb.count_min);
  pb.count_max = t.get_int("world.periphery_blocks.count_max", pb.count_max);
  pb.size_min_frac = t.get_double("world.periphery_blocks.size_min_frac", pb.size_min_frac);
  pb.size_max_frac = t.get_double("world.periphery_blocks.size_max_frac", pb.size_max_frac);
  pb.band_frac = t.get_double("world.periphery_blocks.band_frac", pb.band_frac);
  auto& pd = g.poisson_disks;
  pd.density = t.get_double("world.poisson_disks.density", pd.density);
  pd.radius_min_frac = t.get_double("world.poisson_disks.radius_min_frac", pd.radius_min_frac);
  pd.radius_max_frac = t.get_double("world.poisson_disks.radius_max_frac", pd.radius_max_frac);
  auto& bw = g.block_world;
  bw.count_min = t.get_int("world.block_world.count_min", bw.count_min);
  bw.count_max = t.get_int("world.block_world.count_max", bw.count_max);
  bw.size_min_frac = t.get_double("world.block_world.size_min_frac", bw.size_min_frac);
  bw.size_max_frac = t.get_double("world.block_world.size_max_frac", bw.size_max_frac);
  bw.rotated_fraction = t.get_double("world.block_world.rotated_fraction", bw.rotated_fraction);
  validate(g, "world.");
}

}  // namespace

ExperimentConfig read_experiment(ConfigTree& t) {
  ExperimentConfig c;
  c.seed = t.get_uint64("seed", c.seed);
  c.episode.budget = t.get_double("budget", c.episode.budget);
  c.episode.horizon = t.get_int("horizon", c.episode.horizon);
  c.nodes = t.get_int("nodes", c.nodes);
  if (c.nodes < 2) throw InputError(t.where("nodes") + " must be at least 2 (the start and one more node)");
  if (c.nodes > 200000) throw InputError(t.where("nodes") + " must be at most 200000");
  c.threads = t.get_int("threads", c.threads);
  if (c.threads < 0) throw InputError(t.where("threads") + " must be >= 0 (0 = all cores)");
  c.policy.lambda = t.get_double("lambda", c.policy.lambda);
  if (!(c.policy.lambda >= 0) || std::isinf(c.policy.lambda)) throw InputError(t.where("lambda") + " must be a finite number >= 0");
  c.policies = t.get_strings("policies", builtin_policy_names());
  if (c.policies.empty()) throw InputError(t.where("policies") + " must name at least one policy");
  for (const auto& p : c.policies) {
    try {
      check_policy_name(p);
    } catch (const InputError& e) {
      throw InputError(t.origin() + ": " + e.what());
    }
  }
  if (t.has("start")) {
    const auto s = t.get_doubles("start", {});
    if (s.size() != 3) throw InputError(t.where("start") + " must be [x, y, heading_deg]");
    c.start = Pose2D{s[0], s[1], s[2] * kPi / 180.0};
  } else {
    t.mark_used("start");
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
    throw InputError(t.origin() + ": " + e.what());
  }

  c.sensor.fov_deg = t.get_double("sensor.fov_deg", c.sensor.fov_deg);
  c.sensor.rays = t.get_int("sensor.rays", c.sensor.rays);
  c.sensor.range = t.get_double("sensor.range", c.sensor.range);
  try {
    validate(c.sensor, "sensor.");
  } catch (const InputError& e) {
    throw InputError(t.origin() + ": " + e.what());
  }

  const bool has_maps = t.has("world.maps");
  if (has_maps && t.has("world.generator"))
    throw InputError(t.origin() + ": world.maps and world.generator are exclusive; give one world source");
  if (has_maps) {
    c.world.from_maps = true;
    c.world.maps = t.get_strings("world.maps", {});
    if (c.world.maps.empty()) throw InputError(t.where("world.maps") + " must list at least one map file");
    c.world.map_resolution = t.get_double("world.resolution", 0.0);
    // Relative map paths are relative to the config file, as a user writing the config would expect.
    const auto base = std::filesystem::path(t.origin()).parent_path();
    for (auto& m : c.world.maps)
      if (std::filesystem::path(m).is_relative() && !std::filesystem::exists(m) && std::filesystem::exists(base / m))
        m = (base / m).string();
    if (t.has("eval.worlds"))
      throw InputError(t.where("eval.worlds") + " applies to generated worlds; with world.maps every map is one world");
    t.mark_used("eval.worlds");
  } else {
    try {
      read_generator(t, c.world.generator);
    } catch (const InputError& e) {
      throw InputError(t.origin() + ": " + e.what());
    }
    c.worlds = t.get_int("eval.worlds", c.worlds);
    if (c.worlds < 1) throw InputError(t.where("eval.worlds") + " must be at least 1");
  }
  c.node_sets = t.get_int("eval.node_sets", c.node_sets);
  if (c.node_sets < 1) throw InputError(t.where("eval.node_sets") + " must be at least 1");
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
  return c;
}

}  // namespace explore
