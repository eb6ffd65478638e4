// Benchmarks of the 2D hot paths at the paper's scale (500 x 500 cells, |A| = 300, default laser).
// The target (issue 2): one heuristic decision, all six metrics for 300 candidates on a belief about
// half explored, in <= 5 ms on one core. Results are recorded in docs/PERFORMANCE.md.
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>

#include "explore/belief.h"
#include "explore/core/rng.h"
#include "explore/episode/instance.h"
#include "explore/gain/fused_walk.h"
#include "explore/gain/info_gain.h"
#include "explore/learn/features.h"
#include "explore/learn/q_model.h"
#include "explore/oracle/oracle.h"
#include "explore/world/generator.h"
#include "explore/planner.h"
#include "explore/world/geodesic.h"
#include "hand_fused_walk.h"

namespace {

using namespace explore;

struct Fixture {
  ProblemInstance instance;
  std::unique_ptr<EvidenceGrid> belief;
  double known_fraction = 0.0;
};

/// A paper-scale instance and a belief integrated from random nodes' scans until half of the cells the
/// node set can see have been measured at least once ("half explored").
const Fixture& fixture(const std::string& generator) {
  static std::map<std::string, std::unique_ptr<Fixture>> cache;
  auto& slot = cache[generator];
  if (slot) return *slot;
  slot = std::make_unique<Fixture>();
  GeneratorConfig g(generator);
  auto world = std::make_shared<const World>(generate_world(g, 7));
  slot->instance = build_instance(world, sample_nodes(*world, 300, 11), LaserConfig{}, "bench");
  slot->belief = std::make_unique<EvidenceGrid>(world->geometry, BeliefConfig{});
  // Cells any node can see: the reachable part of the map.
  std::vector<std::uint8_t> visible(world->cells.size(), 0);
  for (const auto& v : slot->instance.views)
    for (std::uint32_t c : v.cells.decoded()) visible[c] = 1;
  std::size_t visible_count = 0;
  for (auto x : visible) visible_count += x;
  Rng rng(3);
  for (int i = 0; i < 300; ++i) {
    slot->belief->integrate(slot->instance.views[rng.index(300)]);
    std::size_t known = 0;
    for (std::uint32_t c = 0; c < visible.size(); ++c)
      known += visible[c] && slot->belief->probability(c) != static_cast<float>(BeliefConfig{}.prior);
    slot->known_fraction = static_cast<double>(known) / visible_count;
    if (slot->known_fraction >= 0.5) break;
  }
  return *slot;
}

void BM_HeuristicDecision(benchmark::State& state, const std::string& generator) {
  const Fixture& f = fixture(generator);
  std::size_t cells = 0;
  for (const auto& v : f.instance.views) cells += v.cells.size();
  for (auto _ : state) {
    double sum = 0;
    for (const auto& view : f.instance.views) {
      const GainVector g = evaluate_gain(*f.belief, view);
      sum += g[0] + g[1] + g[2] + g[3] + g[4] + g[5];
    }
    benchmark::DoNotOptimize(sum);
  }
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(cells), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["candidates"] = static_cast<double>(f.instance.views.size());
  state.counters["known_fraction"] = f.known_fraction;
  state.counters["fan_cells"] = static_cast<double>(cells);
}
BENCHMARK_CAPTURE(BM_HeuristicDecision, parallel_lines, std::string("parallel_lines"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_HeuristicDecision, block_world, std::string("block_world"))->Unit(benchmark::kMillisecond);

/// BM_HeuristicDecision with each view walked twice in a row. The second walk of a view finds its
/// cells in cache and its branches just seen by the predictor, so the time above BM_HeuristicDecision is
/// what a walk costs without those misses (docs/PERFORMANCE.md, "The class as a mask").
void BM_EachViewTwice(benchmark::State& state, const std::string& generator) {
  const Fixture& f = fixture(generator);
  for (auto _ : state) {
    double sum = 0;
    for (const auto& view : f.instance.views)
      for (int twice = 0; twice < 2; ++twice)
        for (double x : evaluate_gain(*f.belief, view)) sum += x;
    benchmark::DoNotOptimize(sum);
  }
}
BENCHMARK_CAPTURE(BM_EachViewTwice, block_world, std::string("block_world"))->Unit(benchmark::kMillisecond);

/// One heuristic's decision as its policy makes it: only its own metric for the 300 candidates
/// (evaluate_metric, the walk of that metric alone), cold. state.range(0) is the GainVector index.
void BM_OneHeuristicDecision(benchmark::State& state, const std::string& generator) {
  const Fixture& f = fixture(generator);
  const int metric = static_cast<int>(state.range(0));
  std::size_t cells = 0;
  for (const auto& v : f.instance.views) cells += v.cells.size();
  for (auto _ : state) {
    double sum = 0;
    for (const auto& view : f.instance.views) sum += evaluate_metric(*f.belief, view, metric);
    benchmark::DoNotOptimize(sum);
  }
  state.SetLabel(metric_name(metric));
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(cells), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK_CAPTURE(BM_OneHeuristicDecision, parallel_lines, std::string("parallel_lines"))
    ->ArgName("metric")
    ->DenseRange(0, 5)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OneHeuristicDecision, block_world, std::string("block_world"))
    ->ArgName("metric")
    ->DenseRange(0, 5)
    ->Unit(benchmark::kMillisecond);

/// The walk of BM_HeuristicDecision in three forms, on the same views in the same run (the A/B of the
/// metric plug-ins, docs/PERFORMANCE.md): 0 = the hand-fused loop of the six metrics
/// (bench/hand_fused_walk.h), 1 = the plug-in walk of the same six, 2 = the plug-in walk of the whole
/// registry (the six plus unknown_count), which is what evaluate_gain runs.
void BM_FusedWalk(benchmark::State& state, const std::string& generator) {
  const Fixture& f = fixture(generator);
  using Six = MetricList<metrics::AverageEntropy, metrics::OcclusionAware, metrics::UnobservedVoxel,
                         metrics::RearSideVoxel, metrics::RearSideEntropy, metrics::ProximityCount>;
  const int form = static_cast<int>(state.range(0));
  std::size_t cells = 0;
  for (const auto& v : f.instance.views) cells += v.cells.size();
  for (auto _ : state) {
    double sum = 0;
    for (const auto& view : f.instance.views) {
      if (form == 0) {
        const auto g = explore_reference::hand_fused_six(*f.belief, view);
        sum += g[0] + g[1] + g[2] + g[3] + g[4] + g[5];
      } else if (form == 1) {
        const auto g = fused_walk(*f.belief, view, Six{});
        sum += g[0] + g[1] + g[2] + g[3] + g[4] + g[5];
      } else {
        const GainVector g = evaluate_gain(*f.belief, view);
        for (double x : g) sum += x;
      }
    }
    benchmark::DoNotOptimize(sum);
  }
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(cells), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK_CAPTURE(BM_FusedWalk, block_world, std::string("block_world"))
    ->ArgName("form")
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond);

/// Geodesic travel costs for every pair of 300 nodes on a 1000 x 1000 map (block_world at 0.5 m), on
/// state.range(0) threads. Target (travel.cost: geodesic): <= 1 s on 2 threads.
void BM_GeodesicAllPairs(benchmark::State& state) {
  static const auto world = [] {
    GeneratorConfig g("block_world");
    g.width = g.height = 1000;
    g.resolution = 0.5;
    return std::make_shared<const World>(generate_world(g, 3));
  }();
  static const std::vector<Pose> nodes = sample_nodes(*world, 300, 5);
  const int threads = static_cast<int>(state.range(0));
  std::size_t finite = 0;
  for (auto _ : state) {
    const std::vector<double> table = geodesic_distance_table(*world, nodes, threads);
    finite = 0;
    for (double d : table) finite += std::isfinite(d);
    benchmark::DoNotOptimize(table.data());
  }
  state.counters["free_cells"] = static_cast<double>(world->count(CellState::Free));
  state.counters["finite_pairs"] = static_cast<double>(finite);
}
BENCHMARK(BM_GeodesicAllPairs)->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_BeliefIntegrate(benchmark::State& state) {
  const Fixture& f = fixture("block_world");
  EvidenceGrid belief(f.instance.world->geometry, BeliefConfig{});
  std::size_t i = 0;
  for (auto _ : state) {
    belief.integrate(f.instance.views[i++ % f.instance.views.size()]);
  }
}
BENCHMARK(BM_BeliefIntegrate)->Unit(benchmark::kMicrosecond);

void BM_BuildInstance(benchmark::State& state) {
  GeneratorConfig g("block_world");
  auto world = std::make_shared<const World>(generate_world(g, 7));
  const auto nodes = sample_nodes(*world, 300, 11);
  for (auto _ : state) {
    auto inst = build_instance(world, nodes, LaserConfig{}, "bench");
    benchmark::DoNotOptimize(inst.coverable);
  }
}
BENCHMARK(BM_BuildInstance)->Unit(benchmark::kMillisecond);

/// One oracle query: a GCB plan from the start of the paper-scale instance (T = 30, B = 2500).
void BM_OraclePlan(benchmark::State& state, const std::string& generator) {
  const Fixture& f = fixture(generator);
  std::vector<std::uint8_t> covered(f.instance.object_count(), 0), visited(f.instance.nodes.size(), 0);
  visited[0] = 1;
  for (std::uint32_t id : f.instance.object_hits[0]) covered[id] = 1;
  std::size_t route = 0;
  for (auto _ : state) {
    const OraclePlan plan = plan_gcb(f.instance, covered, visited, 0, 2500.0, 30);
    route = plan.route.size();
    benchmark::DoNotOptimize(plan.gain);
  }
  state.counters["route_nodes"] = static_cast<double>(route);
}
BENCHMARK_CAPTURE(BM_OraclePlan, periphery_blocks, std::string("periphery_blocks"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OraclePlan, parallel_lines, std::string("parallel_lines"))->Unit(benchmark::kMillisecond);

/// The oracle's plan (plan_oracle) from the same state, by planner: 0 = GCB alone (exponent 1, no local
/// search: the oracle before the family), 1 = {1, 0} without local search, 2 = {1, 0} with local search
/// on its best plan (the default), 3 = {1, 0.5, 0} with local search on its best plan, 4 = {1, 0.5, 0}
/// with local search on each member, 5 = {1, 0} with local search on each member. One Q label with train.oracle_replan
/// false costs one such plan.
void BM_OracleFamilyPlan(benchmark::State& state, const std::string& generator) {
  const Fixture& f = fixture(generator);
  std::vector<std::uint8_t> covered(f.instance.object_count(), 0), visited(f.instance.nodes.size(), 0);
  visited[0] = 1;
  for (std::uint32_t id : f.instance.object_hits[0]) covered[id] = 1;
  const int planner = static_cast<int>(state.range(0));
  OracleConfig config;
  config.exponents = planner == 0                   ? std::vector<double>{1.0}
                     : planner <= 2 || planner == 5 ? std::vector<double>{1.0, 0.0}
                                                    : std::vector<double>{1.0, 0.5, 0.0};
  config.local_search = planner <= 1 ? LocalSearch::None : planner <= 3 ? LocalSearch::Best : LocalSearch::Each;
  std::size_t gain = 0;
  for (auto _ : state) {
    const OraclePlan plan = plan_oracle(f.instance, covered, visited, 0, 2500.0, 30, config);
    gain = plan.gain;
    benchmark::DoNotOptimize(plan.gain);
  }
  state.counters["gain"] = static_cast<double>(gain);
}
BENCHMARK_CAPTURE(BM_OracleFamilyPlan, periphery_blocks, std::string("periphery_blocks"))
    ->ArgName("planner")
    ->DenseRange(0, 5)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OracleFamilyPlan, block_world, std::string("block_world"))
    ->ArgName("planner")
    ->DenseRange(0, 5)
    ->Unit(benchmark::kMillisecond);

/// The same planners from 200 mid-episode states of the fixture's instance (random feasible roll-ins of
/// 0 to 28 steps from node 0, B = 2500, T = 30, seed 3), the states Q labels and the hallucinating
/// oracle's roll-outs start from: the budget often binds there, and local search works over several
/// rounds. An iteration plans from all 200 states (items_per_second: plans per second).
void BM_OracleFamilyPlanMidEpisode(benchmark::State& state, const std::string& generator) {
  const Fixture& f = fixture(generator);
  const ProblemInstance& inst = f.instance;
  struct Start {
    std::vector<std::uint8_t> covered, visited;
    int current = 0;
    double budget = 2500.0;
    int steps = 30;
  };
  std::vector<Start> starts;
  Rng rng(3);
  for (int s = 0; s < 200; ++s) {
    Start st{std::vector<std::uint8_t>(inst.object_count(), 0), std::vector<std::uint8_t>(inst.nodes.size(), 0)};
    st.visited[0] = 1;
    for (std::uint32_t id : inst.object_hits[0]) st.covered[id] = 1;
    const int steps = static_cast<int>(rng.index(29));
    for (int i = 0; i < steps; ++i) {
      int v;
      do v = static_cast<int>(rng.index(inst.nodes.size()));
      while (st.visited[v]);
      if (inst.distance(st.current, v) > st.budget) break;
      st.budget -= inst.distance(st.current, v);
      st.visited[v] = 1, st.current = v, --st.steps;
      for (std::uint32_t id : inst.object_hits[v]) st.covered[id] = 1;
    }
    starts.push_back(std::move(st));
  }
  OracleConfig config;
  if (state.range(0) <= 1) config.local_search = LocalSearch::None;
  if (state.range(0) == 0) config.exponents = {1.0};
  std::size_t gain = 0;
  for (auto _ : state)
    for (const Start& st : starts)
      gain += plan_oracle(inst, st.covered, st.visited, st.current, st.budget, st.steps, config).gain;
  benchmark::DoNotOptimize(gain);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(starts.size()));
  state.counters["plans"] = static_cast<double>(starts.size());  // per iteration: real time / plans is one plan
}
BENCHMARK_CAPTURE(BM_OracleFamilyPlanMidEpisode, periphery_blocks, std::string("periphery_blocks"))
    ->ArgName("planner")
    ->DenseRange(0, 2)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OracleFamilyPlanMidEpisode, block_world, std::string("block_world"))
    ->ArgName("planner")
    ->DenseRange(0, 2)
    ->Unit(benchmark::kMillisecond);

/// One learned decision: the 16 features of all 300 candidates on the half-explored belief, and the
/// forest's prediction for each (50 trees grown on 10,000 rows, min 5 samples per leaf, the defaults).
void BM_LearnedDecision(benchmark::State& state) {
  const Fixture& f = fixture("block_world");
  std::vector<FeatureVector> x;
  std::vector<float> y;
  Rng rng(1);
  for (int i = 0; i < 10000; ++i) {
    FeatureVector v;
    for (auto& e : v) e = static_cast<float>(rng.uniform());
    x.push_back(v);
    y.push_back(v[0] + v[5] - v[7] + static_cast<float>(rng.uniform(0, 0.3)));
  }
  // The features of train.features' default (the 16 of the paper's set), computed as LearnedPolicy
  // computes them: only those the model reads. With every feature asked for, the pairwise ones
  // (features 17-19, quadratic in the candidates) made this 1.4 times slower than what a default
  // model's decision costs (docs/PERFORMANCE.md, the bisect of BM_LearnedDecision).
  const QModel model = QModel::train(x, y, RegressorConfig{}, 1, 0, FeatureMask::legacy16());
  EpisodeConfig cfg;
  Episode ep(f.instance, cfg);
  ep.belief = *f.belief;
  const std::vector<int> feasible = ep.feasible_actions();
  const bool cached = state.range(0) != 0;
  const double p0 = ep.belief.probability(0);
  for (auto _ : state) {
    // Cold: a belief change (one cell set to its own value) makes every cached gain stale, so all 300
    // views are walked, as at an episode's first decision. Cached: the gains are kept (what a decision
    // costs when no belief update reached any candidate; in an episode it is in between).
    if (!cached) ep.belief.set_probability(0, p0);
    const auto features = compute_features(ep, feasible, model.features());
    const auto q = model.predict(features);
    benchmark::DoNotOptimize(q.data());
  }
  state.counters["candidates"] = static_cast<double>(feasible.size());
}
BENCHMARK(BM_LearnedDecision)->ArgName("cached")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

/// A 50 x 50 m building at 0.05 m (1000 x 1000 cells) as a robot's map half way through: rooms of 5 m
/// with 1 m doors, the western half mapped (free and walls), the eastern half unknown.
OccupancyGridMap half_mapped_building() {
  OccupancyGridMap m;
  m.width = m.height = 1000;
  m.resolution = 0.05;
  m.data.assign(1000 * 1000, -1);
  for (int y = 0; y < 1000; ++y)
    for (int x = 0; x < 500; ++x) {
      const bool wall_x = x % 100 == 0 && (y % 100) / 20 != 2, wall_y = y % 100 == 0 && (x % 100) / 20 != 2;
      m.data[static_cast<std::size_t>(y) * 1000 + x] = static_cast<std::int8_t>(wall_x || wall_y ? 100 : 0);
    }
  return m;
}

/// Planner::next_view on that map with 300 candidates sampled in its known free space, the real-map
/// problem (8 m laser of 64 rays over 90°, B = 150 m, T = 30), unobserved_voxel. belief 0: straight-line
/// travel; 1: routes planned on the belief, a decision on a belief the planner has planned on before
/// (its travel grid is kept between decisions); 2: the same, the first decision of a planner that has
/// just been given the map (the travel grid built from it). Each call rebuilds the episode state from
/// the belief, as the ROS node's every decision does (issue 30's target: at most 50 ms, the first
/// map included).
PlannerConfig next_view_config(int belief, int threads = 1) {
  PlannerConfig c;
  c.threads = threads;
  c.grid.width = c.grid.height = 1000;
  c.grid.resolution = 0.05;
  LaserConfig laser;
  laser.fov_deg = 90, laser.rays = 64, laser.range = 8;
  c.sensor = laser;
  c.episode.budget = 150;
  c.episode.horizon = 30;
  c.episode.travel_known = belief ? TravelKnown::Belief : TravelKnown::Truth;
  c.policy = "unobserved_voxel";
  return c;
}

void BM_PlannerNextView(benchmark::State& state) {
  const int belief = static_cast<int>(state.range(0));
  const OccupancyGridMap map = half_mapped_building();
  auto fresh = [&] {
    auto p = std::make_unique<Planner>(next_view_config(belief));
    p->set_belief(map);
    p->sample_candidates(300, 7);
    return p;
  };
  std::unique_ptr<Planner> planner = fresh();
  const Pose at{12.5, 12.5, 0.0};  // in a room of the mapped half
  std::size_t route = 0;
  for (auto _ : state) {
    if (belief == 2) {
      state.PauseTiming();
      planner = fresh();
      state.ResumeTiming();
    }
    const ViewChoice v = planner->next_view(at, 150, 30);
    planner->mark_visited(v.index, false);  // the same state again
    route = v.route.size();
    benchmark::DoNotOptimize(v.index);
  }
  state.counters["route_poses"] = static_cast<double>(route);
}
BENCHMARK(BM_PlannerNextView)->ArgName("belief")->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

/// Everything a new map costs a planner that has one already (what the ROS node does on each /map):
/// set_belief with the half-mapped building, 300 candidates sampled in its known free space (their views
/// cast), and one next_view with routes on the belief. belief 0: straight lines; 1: belief routes.
/// threads: PlannerConfig::threads (views cast and gains walked side by side; the same choices).
void BM_PlannerNewMap(benchmark::State& state) {
  const int belief = static_cast<int>(state.range(0));
  const OccupancyGridMap map = half_mapped_building();
  Planner planner(next_view_config(belief, static_cast<int>(state.range(1))));
  planner.set_belief(map);
  planner.sample_candidates(300, 7);
  const Pose at{12.5, 12.5, 0.0};
  std::uint64_t seed = 7;
  for (auto _ : state) {
    planner.set_belief(map);
    planner.sample_candidates(300, ++seed);
    const ViewChoice v = planner.next_view(at, 150, 30);
    benchmark::DoNotOptimize(v.index);
  }
}
BENCHMARK(BM_PlannerNewMap)
    ->ArgNames({"belief", "threads"})
    ->ArgsProduct({{0, 1}, {1, 2}})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
