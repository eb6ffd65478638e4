#include "explore/experiment/instances.h"

#include <cstdio>

#include "explore/core/error.h"
#include "explore/core/memory.h"
#include "explore/core/parallel.h"
#include "explore/core/splits.h"
#include "explore/world/generator.h"
#include "explore/world/node_set.h"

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
  auto nodes = sample_nodes(*world, c.nodes, stream_node_set_seed(c.seed, stream, w, k), c.start, c.views);
  std::string label = label_prefix + world->source + " / node set " + std::to_string(k);
  return build_instance(std::move(world), std::move(nodes), c.sensor, std::move(label), c.travel, 1);
}

}  // namespace

ProblemInstance build_eval_instance(const ExperimentConfig& c, std::shared_ptr<const World> world, std::size_t w,
                                    std::size_t k) {
  return node_set_instance(c, c.split, std::move(world), w, k, "");
}

namespace {

std::vector<ProblemInstance> build_instances(const ExperimentConfig& e, Stream stream, const std::string& tag,
                                             int worlds, int node_sets, int threads) {
  std::vector<std::shared_ptr<const World>> world_list(worlds);
  parallel_for(world_list.size(), threads, [&](std::size_t w) {
    world_list[w] = std::make_shared<const World>(
        generate_world(e.world.generator, stream_world_seed(e.seed, stream, w)));
  });
  std::vector<ProblemInstance> out(static_cast<std::size_t>(worlds) * node_sets);
  require_memory_for_episodes(world_list, static_cast<std::size_t>(threads), 0, "train");
  auto build = [&](std::size_t i) {
    const std::size_t w = i / node_sets, k = i % node_sets;
    out[i] = node_set_instance(e, stream, world_list[w], w, k, tag + " ");
  };
  // Training keeps every instance, and their views can dominate memory (3D: about 110 MB per desk of
  // 50 views): the first instance tells what all of them will need.
  build(0);
  double view_bytes = 0;
  for (const auto& v : out[0].views)
    view_bytes += 4.0 * static_cast<double>(v.cells.size() + v.ray_begin.size() + v.ray_hit.size() + v.ray_free_end.size() +
                                            v.free_cells.size() + v.hit_cells.size());
  char detail[128];
  std::snprintf(detail, sizeof detail, "%zu %s instances whose views take about %.0f MB each", out.size(), tag.c_str(),
                view_bytes / 1e6);
  require_memory(view_bytes * static_cast<double>(out.size()), "train", detail,
                 "use fewer train.worlds / train.node_sets, fewer nodes, or fewer camera rays (sensor.camera.stride)");
  parallel_for(out.size() - 1, threads, [&](std::size_t i) { build(i + 1); });
  return out;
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
  ctx.train_instances = build_instances(experiment, Stream::Train, "train", train.worlds, train.node_sets, threads);
  ctx.validation_instances =
      build_instances(experiment, Stream::Dev, "validation", train.validation_worlds, train.validation_node_sets, threads);
  return ctx;
}

}  // namespace explore
