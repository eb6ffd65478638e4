#include "explore/experiment/instances.h"

#include <cstdio>
#include <optional>

#include "explore/error.h"
#include "explore/core/memory.h"
#include "explore/core/parallel.h"
#include "explore/core/splits.h"
#include "explore/world/generator.h"
#include "explore/world/geodesic.h"
#include "explore/views.h"

namespace explore {

std::uint64_t world_seed(const ExperimentConfig& c, std::size_t w) { return stream_world_seed(c.seed, c.split, w); }

World build_world(const ExperimentConfig& c, std::size_t w) {
  World world = c.world.from_files() ? c.world.load(w, WorldLoadContext{c.sensor, c.threads})
                                     : generate_world(c.world.generator, world_seed(c, w));
  world.validate();
  return world;
}

std::vector<std::shared_ptr<const World>> build_worlds(const ExperimentConfig& c) {
  std::vector<std::shared_ptr<const World>> worlds(c.world_count());
  parallel_for(worlds.size(), resolve_threads(c.threads),
               [&](std::size_t w) { worlds[w] = std::make_shared<const World>(build_world(c, w)); });
  return worlds;
}

namespace {

/// Node set k of world w of a stream, with its views and travel costs: the one way every stage builds
/// an instance. `label_prefix` tells training and validation instances apart in messages.
ProblemInstance node_set_instance(const ExperimentConfig& c, Stream stream, std::shared_ptr<const World> world,
                                  std::size_t w, std::size_t k, const std::string& label_prefix) {
  // A robot with a footprint (travel.inflation) stands and drives only where it fits.
  std::optional<World> fits;
  if (c.episode.travel_inflation > 0) fits.emplace(inflate_obstacles(*world, c.episode.travel_inflation));
  auto nodes =
      sample_nodes(fits ? *fits : *world, c.nodes, stream_node_set_seed(c.seed, stream, w, k), c.start, c.views);
  std::string label = label_prefix + world->source + " / node set " + std::to_string(k);
  return build_instance(std::move(world), std::move(nodes), c.sensor, std::move(label), c.travel, 1,
                        fits ? &*fits : nullptr);
}

}  // namespace

ProblemInstance build_eval_instance(const ExperimentConfig& c, std::shared_ptr<const World> world, std::size_t w,
                                    std::size_t k) {
  return node_set_instance(c, c.split, std::move(world), w, k, "");
}

namespace {

/// The worlds of one stream, generated in parallel.
std::vector<std::shared_ptr<const World>> stream_worlds(const ExperimentConfig& e, Stream stream, int worlds,
                                                        int threads) {
  std::vector<std::shared_ptr<const World>> out(static_cast<std::size_t>(worlds));
  parallel_for(out.size(), threads, [&](std::size_t w) {
    out[w] = std::make_shared<const World>(generate_world(e.world.generator, stream_world_seed(e.seed, stream, w)));
  });
  return out;
}

/// Builds the instances of one stream after those already in `out`: instance i is node set i % node_sets
/// of world i / node_sets.
void build_stream(const ExperimentConfig& e, Stream stream, const std::string& tag,
                  const std::vector<std::shared_ptr<const World>>& worlds, int node_sets, int threads,
                  std::vector<ProblemInstance>& out) {
  const std::size_t built = out.size();
  out.resize(worlds.size() * static_cast<std::size_t>(node_sets));
  parallel_for(out.size() - built, threads, [&](std::size_t j) {
    const std::size_t i = built + j, w = i / node_sets, k = i % node_sets;
    out[i] = node_set_instance(e, stream, worlds[w], w, k, tag + " ");
  });
}

}  // namespace

TrainContext make_train_context(const ExperimentConfig& experiment, const TrainConfig& train) {
  if (experiment.world.from_files())
    throw InputError("train: training needs a world generator (world.generator); evaluate on maps with explore eval");
  TrainContext ctx;
  ctx.seed = experiment.seed;
  ctx.episode = experiment.episode;
  ctx.threads = experiment.threads;
  ctx.train = train;
  const int threads = resolve_threads(experiment.threads);
  const auto train_worlds = stream_worlds(experiment, Stream::Train, train.worlds, threads);
  const auto validation_worlds = stream_worlds(experiment, Stream::Validation, train.validation_worlds, threads);
  std::vector<std::shared_ptr<const World>> worlds = train_worlds;
  worlds.insert(worlds.end(), validation_worlds.begin(), validation_worlds.end());
  require_memory_for_episodes(worlds, static_cast<std::size_t>(threads), 0, "train");
  // Training keeps every instance, and their views dominate its memory (3D: about 33 MB per desk of 50
  // views, docs/PERFORMANCE.md): the first instance tells what all of them will need.
  ctx.train_instances.push_back(node_set_instance(experiment, Stream::Train, train_worlds[0], 0, 0, "train "));
  const std::size_t count = train_worlds.size() * static_cast<std::size_t>(train.node_sets) +
                            validation_worlds.size() * static_cast<std::size_t>(train.validation_node_sets);
  const double instance_bytes = static_cast<double>(ctx.train_instances[0].heap_bytes());
  char detail[160];
  std::snprintf(detail, sizeof detail, "%zu train and validation instances of about %.0f MB each, mostly their views",
                count, instance_bytes / 1e6);
  require_memory(
      episode_memory_bytes(worlds, static_cast<std::size_t>(threads), 0) + instance_bytes * static_cast<double>(count),
      "train", detail,
      "use fewer train.worlds / train.node_sets, fewer nodes, or fewer camera rays (sensor.camera.stride)");
  build_stream(experiment, Stream::Train, "train", train_worlds, train.node_sets, threads, ctx.train_instances);
  build_stream(experiment, Stream::Validation, "validation", validation_worlds, train.validation_node_sets, threads,
               ctx.validation_instances);
  return ctx;
}

}  // namespace explore
