#include "explore/eval/prior_pool.h"

#include <algorithm>

#include "explore/error.h"
#include "explore/core/memory.h"
#include "explore/core/parallel.h"
#include "explore/world/generator.h"

namespace explore {

bool needs_prior_pool(const ExperimentConfig& c) {
  return std::find(c.policies.begin(), c.policies.end(), "hallucinating_oracle") != c.policies.end();
}

World build_prior_world(const ExperimentConfig& c, const GridGeometry& g, std::size_t k) {
  if (!c.prior.available) throw InputError("hallucinating_oracle.prior: no prior generator for these worlds");
  const std::uint64_t seed = stream_world_seed(c.seed, Stream::Prior, k);
  GeneratorConfig gen = c.prior.generator.draw(seed);  // a mixture's generator for this pool world
  gen.width = g.width, gen.height = g.height, gen.resolution = g.resolution;
  if (gen.volumetric()) gen.depth = g.depth;
  World w = generate_world(gen, seed);
  if (w.geometry.width != g.width || w.geometry.height != g.height || w.geometry.depth != g.depth)
    throw InputError("hallucinating_oracle.prior: generator " + gen.name() + " does not produce a " +
                     std::to_string(g.width) + " x " + std::to_string(g.height) + " x " + std::to_string(g.depth) +
                     " grid");
  w.geometry.origin_x = g.origin_x, w.geometry.origin_y = g.origin_y, w.geometry.origin_z = g.origin_z;
  w.source = gen.name() + " prior seed " + std::to_string(k);
  return w;
}

std::shared_ptr<const HallucinationPool> build_prior_pool(const ExperimentConfig& c,
                                                          const std::vector<std::shared_ptr<const World>>& worlds) {
  auto pool = std::make_shared<HallucinationPool>();
  pool->sensor = c.sensor;
  pool->oracle = c.policy.oracle;
  for (const auto& w : worlds) {
    const bool known = std::any_of(pool->groups.begin(), pool->groups.end(), [&](const HallucinationPool::Group& g) {
      return g.geometry.same_placement(w->geometry);
    });
    if (!known) pool->groups.push_back({w->geometry, {}});
  }
  const std::size_t K = static_cast<std::size_t>(c.policy.hallucination.pool_size);
  double cells = 0;  // one byte per cell of every pool world, plus a generator's scratch (dense ids) per thread
  for (const auto& group : pool->groups) cells += static_cast<double>(group.geometry.size());
  require_memory(cells * (static_cast<double>(K) + 4.0 * resolve_threads(c.threads)), "hallucinating_oracle",
                 std::to_string(K) + " prior worlds per grid, " + std::to_string(pool->groups.size()) + " grid(s)",
                 "use a smaller hallucinating_oracle.pool_size");
  for (auto& group : pool->groups) {
    group.worlds.resize(K);
    parallel_for(K, resolve_threads(c.threads), [&](std::size_t k) {
      group.worlds[k] = std::make_shared<const World>(build_prior_world(c, group.geometry, k));
    });
  }
  return pool;
}

PolicySettings policy_settings_for(const ExperimentConfig& c, const std::vector<std::shared_ptr<const World>>& worlds) {
  PolicySettings s = c.policy;
  if (needs_prior_pool(c)) s.pool = build_prior_pool(c, worlds);
  return s;
}

}  // namespace explore
