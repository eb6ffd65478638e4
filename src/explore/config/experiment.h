#pragma once
// The experiment configuration shared by `explore eval` (and later `explore train`): every parameter
// with its documented default (docs/CONFIG.md). Loading validates everything up front.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "explore/config/config_tree.h"
#include "explore/episode/episode.h"
#include "explore/policy/policy.h"
#include "explore/sensor/laser.h"
#include "explore/world/generators.h"
#include "explore/world/node_set.h"

namespace explore {

/// Where the ground-truth worlds come from: a generator (eval.worlds seeded draws) or map files.
struct WorldSource {
  bool from_maps = false;
  GeneratorConfig generator;
  std::vector<std::string> maps;  ///< map_server YAML files or bare PGMs
  double map_resolution = 0.0;    ///< metres per pixel for bare PGMs (world.resolution)
};

struct ExperimentConfig {
  std::uint64_t seed = 1;       ///< master seed; every random choice derives from it
  EpisodeConfig episode;        ///< budget, horizon, belief
  int nodes = 300;              ///< |A|: nodes per node set, start included
  std::optional<Pose2D> start;  ///< start pose [x, y, heading_deg]; default: first sampled node
  LaserConfig sensor;
  PolicySettings policy;        ///< lambda
  std::vector<std::string> policies;
  WorldSource world;
  int worlds = 10;              ///< eval.worlds: generated worlds (generator source only)
  int node_sets = 10;           ///< eval.node_sets: random node sets per world
  std::vector<int> snapshot_steps = {7, 15, 30};
  int snapshot_instance = 0;    ///< which instance's episodes are drawn
  int threads = 0;              ///< 0 = all cores

  int world_count() const { return world.from_maps ? static_cast<int>(world.maps.size()) : worlds; }
  int instance_count() const { return world_count() * node_sets; }
};

/// Reads and validates an experiment from a config tree (overrides already applied) and records the
/// resolved values in the tree. The caller reads any other sections, then calls check_unknown_keys().
ExperimentConfig read_experiment(ConfigTree& tree);

}  // namespace explore
