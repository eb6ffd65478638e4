// One decision of the hallucinating oracle on the 2D paper preset (configs/paper2d_periphery_blocks.yaml:
// |A| = 300, T = 30, B = 2500) with K = 64 prior worlds on 2 threads, as docs/PERFORMANCE.md records.
// BM_LayPool is the once-per-episode cost of laying the K pool worlds on the instance's nodes and
// absorbing the start scan (reweight 0, composite 1);
// BM_Decision the cost of each decision after it (the posterior's update, K x |A_feas| oracle
// roll-outs), at the first step (30 steps left: the longest roll-outs) and after 10 oracle steps, with
// the reweight (0) and the composite (1) posterior; BM_CompositeUpkeep the composite posterior's update
// by one scan alone (its cells written into the K samples, the views near them cast again).
#include <benchmark/benchmark.h>

#include <memory>

#include "explore/eval/evaluate.h"
#include "explore/eval/prior_pool.h"
#include "explore/experiment/config_tree.h"
#include "explore/experiment/experiment.h"
#include "explore/policy/hallucinating_oracle.h"
#include "explore/policy/oracle_policy.h"
#include "explore/experiment/standard_policies.h"

#ifndef EXPLORE_SOURCE_DIR
#define EXPLORE_SOURCE_DIR "."
#endif

namespace {

using namespace explore;

struct Fixture {
  ExperimentConfig config;
  std::shared_ptr<const HallucinationPool> pool;
  std::unique_ptr<ProblemInstance> instance;
};

const Fixture& fixture() {
  static std::unique_ptr<Fixture> f;
  if (f) return *f;
  f = std::make_unique<Fixture>();
  ConfigTree tree = ConfigTree::from_file(EXPLORE_SOURCE_DIR "/configs/paper2d_periphery_blocks.yaml");
  tree.apply_override("policies=[hallucinating_oracle]");
  tree.apply_override("hallucinating_oracle.pool_size=64");
  tree.apply_override("hallucinating_oracle.threads=2");
  f->config = read_experiment(tree, explore::standard_policies());
  auto world = std::make_shared<const World>(build_world(f->config, 0));
  f->pool = build_prior_pool(f->config, {world});
  f->instance = std::make_unique<ProblemInstance>(build_eval_instance(f->config, world, 0, 0));
  return *f;
}

HallucinationSettings with_posterior(HallucinationSettings h, std::int64_t composite) {
  h.posterior = composite ? Posterior::Composite : Posterior::Reweight;
  return h;
}

void BM_LayPool(benchmark::State& state) {
  const Fixture& f = fixture();
  Episode ep(*f.instance, f.config.episode);
  Rng rng(1);
  for (auto _ : state) {
    HallucinatingOraclePolicy policy(f.pool, with_posterior(f.config.policy.hallucination, state.range(0)));
    policy.observe(ep);
  }
}
BENCHMARK(BM_LayPool)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);

/// The fixture's episode after `steps` decisions of the re-planning oracle.
Episode after_oracle_steps(const Fixture& f, std::int64_t steps) {
  Episode ep(*f.instance, f.config.episode);
  Rng rng(1);
  OraclePolicy oracle(true);
  for (std::int64_t t = 0; t < steps; ++t) ep.apply(oracle.select(ep, ep.feasible_actions(), rng));
  return ep;
}

void BM_Decision(benchmark::State& state) {
  const Fixture& f = fixture();
  Episode ep = after_oracle_steps(f, state.range(0));
  Rng rng(1);
  HallucinatingOraclePolicy policy(f.pool, with_posterior(f.config.policy.hallucination, state.range(1)));
  const auto feasible = ep.feasible_actions();
  policy.select(ep, feasible, rng);  // lays the pool
  for (auto _ : state) benchmark::DoNotOptimize(policy.select(ep, feasible, rng));
  double ess = 0;
  for (double w : policy.weights()) ess += w * w;
  state.counters["feasible"] = static_cast<double>(feasible.size());
  state.counters["pool"] = static_cast<double>(policy.weights().size());
  state.counters["ess"] = ess > 0 ? 1.0 / ess : 0.0;
}
BENCHMARK(BM_Decision)
    ->Args({0, 0})
    ->Args({10, 0})
    ->Args({0, 1})
    ->Args({10, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_CompositeUpkeep(benchmark::State& state) {
  const Fixture& f = fixture();
  const Episode ep = after_oracle_steps(f, state.range(0)), next = after_oracle_steps(f, state.range(0) + 1);
  for (auto _ : state) {
    state.PauseTiming();
    HallucinatingOraclePolicy policy(f.pool, with_posterior(f.config.policy.hallucination, 1));
    policy.observe(ep);  // lays the pool and absorbs the path so far
    state.ResumeTiming();
    policy.observe(next);  // one more scan
  }
}
BENCHMARK(BM_CompositeUpkeep)->Arg(10)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
