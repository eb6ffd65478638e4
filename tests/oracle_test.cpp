// The oracle's route model (TSP-path approximation) and GCB planner against brute force.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>

#include "explore/error.h"
#include "explore/core/rng.h"
#include "explore/episode/episode.h"
#include "explore/oracle/exact.h"
#include "explore/oracle/gcb.h"
#include "explore/oracle/local_search.h"
#include "explore/oracle/oracle.h"
#include "explore/oracle/route.h"
#include "explore/policy/oracle_policy.h"
#include "explore/world/generator.h"
#include "explore/experiment/standard_policies.h"

namespace explore {
namespace {

TEST(Route, ApproximationIsCloseToBruteForceOnSmallSets) {
  Rng rng(5);
  double worst = 1.0;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 2 + static_cast<int>(rng.index(6));  // 2..7 nodes plus the start
    std::vector<std::pair<double, double>> pts(n + 1);
    for (auto& p : pts) p = {rng.uniform(0, 100), rng.uniform(0, 100)};
    const DistanceFn d = [&](int a, int b) {
      return std::hypot(pts[a].first - pts[b].first, pts[a].second - pts[b].second);
    };
    std::vector<int> nodes;
    for (int i = 1; i <= n; ++i) nodes.push_back(i);
    const auto route = approximate_path(0, nodes, d);
    std::vector<int> sorted = route;
    std::sort(sorted.begin(), sorted.end());
    ASSERT_EQ(sorted, nodes) << "the route must visit every node once";
    const double approx = path_length(0, route, d), best = brute_force_path_length(0, nodes, d);
    ASSERT_GE(approx, best - 1e-9);
    worst = std::max(worst, approx / best);
  }
  // Cheapest insertion + 2-opt on ≤ 7 random points stays within 25% of optimal (measured worst ≈ 1.1).
  EXPECT_LT(worst, 1.25);
}

TEST(Route, InsertedNodeKeepsEveryCachedInsertionEqualToAFreshOneBitForBit) {
  // Points on a coarse integer grid, so that equal insertion costs (the tie rules) occur often.
  Rng rng(11);
  for (int trial = 0; trial < 100; ++trial) {
    const int n = 12;
    std::vector<std::pair<double, double>> pts(n);
    for (auto& p : pts) p = {static_cast<double>(rng.index(5)), static_cast<double>(rng.index(5))};
    const DistanceFn d = [&](int a, int b) {
      return std::hypot(pts[a].first - pts[b].first, pts[a].second - pts[b].second);
    };
    std::vector<int> route;
    std::vector<CachedInsertion> cache(n);
    for (int v = 1; v < n; ++v) cache[v].extra = cheapest_insertion(0, route, v, d, cache[v].pos);
    std::vector<int> outside;
    for (int v = 1; v < n; ++v) outside.push_back(v);
    while (!outside.empty()) {
      const std::size_t pick = rng.index(outside.size());
      const int node = outside[pick];
      outside.erase(outside.begin() + static_cast<long>(pick));
      const std::size_t old_size = route.size(), pos = cache[node].pos;
      route.insert(route.begin() + static_cast<long>(pos), node);
      const InsertedNode<DistanceFn> inserted(0, route, node, pos, old_size, d);
      for (int v : outside) {
        inserted.update(v, cache[v]);
        std::size_t fresh_pos;
        const double fresh = cheapest_insertion(0, route, v, d, fresh_pos);
        ASSERT_EQ(cache[v].extra, fresh) << "trial " << trial << ", node " << v;
        ASSERT_EQ(cache[v].pos, fresh_pos) << "trial " << trial << ", node " << v;
      }
    }
  }
}

TEST(Route, TwoOptNeverLengthensAndFixesACrossing) {
  // Square corners visited in a crossing order from (0,0): 0 -> (1,1) -> (1,0) -> (0,1) is worse than
  // 0 -> (1,0) -> (1,1) -> (0,1).
  const std::vector<std::pair<double, double>> pts = {{0, 0}, {1, 1}, {1, 0}, {0, 1}};
  const DistanceFn d = [&](int a, int b) {
    return std::hypot(pts[a].first - pts[b].first, pts[a].second - pts[b].second);
  };
  std::vector<int> route = {1, 2, 3};
  const double before = path_length(0, route, d);
  const double after = two_opt(0, route, d);
  EXPECT_LT(after, before);
  EXPECT_NEAR(after, 3.0, 1e-12);
}

TEST(Route, TwoOptFromAChangedConvergedRouteEqualsAFullRunBitForBit) {
  // Insertions (what GCB and the refills do), ejections with an insertion (destroy and repair) and
  // swaps (local search's moves) of a route 2-opt left converged, on points of a coarse grid (ties):
  // trying first only the moves that remove a new edge must make the same route as a full run.
  Rng rng(17);
  int sparse_runs = 0, reversing_runs = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int n = 24;
    std::vector<std::pair<double, double>> pts(n);
    for (auto& p : pts) p = {static_cast<double>(rng.index(7)), static_cast<double>(rng.index(7))};
    const DistanceFn d = [&](int a, int b) {
      return std::hypot(pts[a].first - pts[b].first, pts[a].second - pts[b].second);
    };
    std::vector<int> route, outside;
    for (int v = 1; v < n; ++v) (rng.uniform() < 0.5 ? route : outside).push_back(v);
    if (outside.empty()) continue;
    TwoOptRun settle;
    two_opt(0, route, d, nullptr, settle);
    ASSERT_TRUE(settle.converged);
    ASSERT_TRUE(two_opt_converged(0, route, d));
    std::vector<int> changed = route;
    const int kind = static_cast<int>(rng.index(3));
    if (kind >= 1)  // take out one or two nodes
      for (int k = 0; k < kind && !changed.empty(); ++k)
        changed.erase(changed.begin() + static_cast<long>(rng.index(changed.size())));
    const std::size_t at = rng.index(changed.size() + 1);
    changed.insert(changed.begin() + static_cast<long>(at), outside[rng.index(outside.size())]);
    std::vector<int> full = changed, sparse = changed;
    TwoOptRun full_run, sparse_run;
    const double full_length = two_opt(0, full, d, nullptr, full_run);
    std::vector<int> place(n, -1);
    for (std::size_t k = 0; k < route.size(); ++k) place[route[k]] = static_cast<int>(k);
    std::vector<std::size_t> fresh;
    ASSERT_TRUE(new_edges(
        route, changed, [&](int v) { return long{place[v]}; }, fresh));
    const double sparse_length = two_opt(0, sparse, d, &fresh, sparse_run);
    ASSERT_EQ(sparse, full) << "trial " << trial;
    ASSERT_EQ(sparse_length, full_length);
    ASSERT_EQ(sparse_run.reversed, full_run.reversed);
    ASSERT_EQ(sparse_run.converged, full_run.converged);
    if (kind == 0) {  // one insertion: the short form GCB calls
      std::vector<int> single = changed;
      TwoOptRun single_run;
      ASSERT_EQ(two_opt(0, single, d, at, single_run), full_length);
      ASSERT_EQ(single, full);
    }
    ++sparse_runs, reversing_runs += full_run.reversed;
  }
  EXPECT_GT(sparse_runs, 300);
  EXPECT_GT(reversing_runs, 20) << "changes that 2-opt improves must be among the cases";
  // Shared nodes out of order: no list (a full run is needed).
  std::vector<std::size_t> fresh;
  const std::vector<int> old_route = {1, 2, 3}, turned = {3, 2, 1};
  EXPECT_FALSE(new_edges(
      old_route, turned, [&](int v) { return long{v - 1}; }, fresh));
  ASSERT_TRUE(new_edges(
      old_route, std::vector<int>{1, 4, 2, 3}, [&](int v) { return v == 4 ? -1L : long{v - 1}; }, fresh));
  EXPECT_EQ(fresh, (std::vector<std::size_t>{1, 2}));  // into 4 and out of it; the end (3) is old
}

TEST(Route, DistanceTableHoldsTheDistanceOfEveryOrderedPairBitForBit) {
  // The table computes each pair once and mirrors it: the route model's insertion caches need
  // d(a, b) == d(b, a) bit for bit, in 2D (hypot) and 3D (the sum of squares).
  Rng rng(23);
  for (const bool flat : {true, false}) {
    std::vector<Pose> nodes(60);
    for (Pose& p : nodes) p = Pose{rng.uniform(-50, 50), rng.uniform(-50, 50), flat ? 0.0 : rng.uniform(-3, 3)};
    nodes[7] = nodes[3];  // a repeated pose: distance 0
    const std::vector<double> table = distance_table(nodes);
    ASSERT_EQ(table.size(), nodes.size() * nodes.size());
    for (std::size_t a = 0; a < nodes.size(); ++a)
      for (std::size_t b = 0; b < nodes.size(); ++b) {
        ASSERT_EQ(table[a * nodes.size() + b], distance(nodes[a], nodes[b])) << a << " " << b;
        ASSERT_EQ(distance(nodes[a], nodes[b]), distance(nodes[b], nodes[a]));
      }
    EXPECT_EQ(table[3 * nodes.size() + 7], 0.0);
  }
}

/// A tiny instance: 40 m x 40 m block world, `n` nodes, short laser.
ProblemInstance tiny_instance(std::uint64_t seed, int n) {
  GeneratorConfig g("block_world");
  g.width = g.height = 40;
  g.set("count_min", 3);
  g.set("count_max", 5);
  g.set("size_min_frac", 0.1);
  g.set("size_max_frac", 0.25);
  auto world = std::make_shared<const World>(generate_world(g, seed));
  LaserConfig laser;
  laser.range = 15;
  laser.rays = 24;
  for (std::uint64_t s = 0;; ++s) {
    try {
      return build_instance(world, sample_nodes(*world, n, seed * 1000 + s), laser, "tiny");
    } catch (const std::exception&) {  // node set sees no object: draw another
    }
  }
}

std::size_t coverage_of(const ProblemInstance& inst, const std::vector<int>& nodes) {
  std::vector<std::uint8_t> covered(inst.object_count(), 0);
  for (std::uint32_t id : inst.object_hits[0]) covered[id] = 1;
  std::size_t gain = 0;
  for (int n : nodes)
    for (std::uint32_t id : inst.object_hits[n])
      if (!covered[id]) covered[id] = 1, ++gain;
  return gain;
}

/// Best gain over all ordered sequences of at most `steps` distinct nodes within the budget.
std::size_t brute_force_best(const ProblemInstance& inst, double budget, int steps) {
  std::size_t best = 0;
  std::vector<int> seq;
  std::function<void(int, double)> rec = [&](int cur, double cost) {
    best = std::max(best, coverage_of(inst, seq));
    if (static_cast<int>(seq.size()) == steps) return;
    for (int v = 1; v < static_cast<int>(inst.nodes.size()); ++v) {
      if (std::find(seq.begin(), seq.end(), v) != seq.end()) continue;
      const double c = cost + inst.distance(cur, v);
      if (c > budget) continue;
      seq.push_back(v);
      rec(v, c);
      seq.pop_back();
    }
  };
  rec(0, 0.0);
  return best;
}

TEST(Oracle, GcbReachesMostOfTheOptimumAndNeverBreaksTheBudget) {
  double ratio_sum = 0;
  int counted = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const ProblemInstance inst = tiny_instance(seed, 9);
    const double budget = 30.0;
    const int steps = 3;
    std::vector<std::uint8_t> covered(inst.object_count(), 0), visited(inst.nodes.size(), 0);
    for (std::uint32_t id : inst.object_hits[0]) covered[id] = 1;
    visited[0] = 1;
    const OraclePlan plan = plan_gcb(inst, covered, visited, 0, budget, steps);
    ASSERT_LE(static_cast<int>(plan.route.size()), steps);
    ASSERT_LE(path_length(0, plan.route, [&](int a, int b) { return inst.distance(a, b); }), budget + 1e-9);
    ASSERT_EQ(plan.gain, coverage_of(inst, plan.route)) << "the plan's gain must be what its route covers";
    const std::size_t best = brute_force_best(inst, budget, steps);
    ASSERT_LE(plan.gain, best);
    if (best > 0) {
      ratio_sum += static_cast<double>(plan.gain) / static_cast<double>(best);
      ++counted;
      EXPECT_GE(static_cast<double>(plan.gain), 0.5 * static_cast<double>(best)) << "seed " << seed;
    }
  }
  ASSERT_GT(counted, 5);
  EXPECT_GE(ratio_sum / counted, 0.8) << "GCB should reach a good fraction of the optimum on average";
}

TEST(Oracle, PolicyStaysFeasibleAndBeatsGreedyOnAverage) {
  double oracle_total = 0, greedy_total = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const ProblemInstance inst = tiny_instance(seed, 40);
    EpisodeConfig cfg;
    cfg.budget = 60;
    cfg.horizon = 6;
    for (bool replan : {true, false}) {
      OraclePolicy oracle(replan);
      const auto r = run_episode(inst, oracle, cfg, 1);
      EXPECT_LE(r.cumulative_cost.back(), cfg.budget + 1e-9);
      if (replan) oracle_total += r.cumulative_reward.back();
    }
    auto greedy = explore::standard_policies()->make("greedy", {});
    greedy_total += run_episode(inst, *greedy, cfg, 1).cumulative_reward.back();
  }
  EXPECT_GE(oracle_total, greedy_total * 0.98);
}

}  // namespace
}  // namespace explore

namespace explore {
namespace {

/// GCB as first written (every candidate's insertion and gain recounted after each addition): the
/// incremental planner must give the same route, gain and cost, bit for bit.
OraclePlan reference_gcb(const ProblemInstance& inst, const std::vector<std::uint8_t>& covered_in,
                         const std::vector<std::uint8_t>& visited, int current, double budget_left, int steps_left,
                         double exponent = 1.0) {
  OraclePlan plan;
  if (steps_left <= 0) return plan;
  const auto d = [&inst](int a, int b) { return inst.distance(a, b); };
  auto marginal = [&](const std::vector<std::uint8_t>& cov, int n) {
    std::size_t g = 0;
    for (std::uint32_t id : inst.object_hits[n]) g += cov[id] == 0;
    return g;
  };
  std::vector<int> candidates;
  std::vector<std::size_t> gain(inst.nodes.size(), 0);
  for (int v = 0; v < static_cast<int>(inst.nodes.size()); ++v) {
    if (visited[v] || d(current, v) > budget_left) continue;
    gain[v] = marginal(covered_in, v);
    if (gain[v] > 0) candidates.push_back(v);
  }
  if (candidates.empty()) return plan;
  int best_single = candidates.front();
  for (int v : candidates)
    if (gain[v] > gain[best_single] || (gain[v] == gain[best_single] && d(current, v) < d(current, best_single)))
      best_single = v;
  std::vector<std::uint8_t> covered = covered_in, in_route(inst.nodes.size(), 0);
  while (static_cast<int>(plan.route.size()) < steps_left) {
    int best = -1;
    std::size_t best_pos = 0;
    double best_ratio = -1, best_extra = 0;
    for (int v : candidates) {
      if (in_route[v] || gain[v] == 0) continue;
      std::size_t pos;
      const double extra = cheapest_insertion(current, plan.route, v, d, pos);
      if (plan.cost + extra > budget_left) continue;
      const double ratio = exponent == 1.0   ? static_cast<double>(gain[v]) / std::max(extra, 1e-6)
                           : exponent == 0.0 ? static_cast<double>(gain[v])
                                             : static_cast<double>(gain[v]) / std::pow(std::max(extra, 1e-6), exponent);
      if (ratio > best_ratio) best_ratio = ratio, best = v, best_pos = pos, best_extra = extra;
    }
    if (best < 0) break;
    plan.route.insert(plan.route.begin() + static_cast<long>(best_pos), best);
    in_route[best] = 1;
    plan.cost += best_extra;
    for (std::uint32_t id : inst.object_hits[best])
      if (!covered[id]) covered[id] = 1, ++plan.gain;
    plan.cost = two_opt(current, plan.route, d);
    for (int v : candidates)
      if (!in_route[v] && gain[v] > 0) gain[v] = marginal(covered, v);
  }
  const std::size_t single_gain = marginal(covered_in, best_single);
  if (single_gain > plan.gain) plan.route = {best_single}, plan.gain = single_gain, plan.cost = d(current, best_single);
  return plan;
}

TEST(Gcb, IncrementalPlannerEqualsTheRecountingOneBitForBit) {
  int plans = 0;
  for (const char* gen : {"periphery_blocks", "parallel_lines", "block_world"}) {
    GeneratorConfig g(gen);
    g.width = g.height = 150;
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      auto world = std::make_shared<const World>(generate_world(g, seed));
      LaserConfig laser;
      laser.range = 30;
      ProblemInstance inst = build_instance(world, sample_nodes(*world, 120, seed + 10), laser, "gcb");
      ProblemInstance unindexed = inst;  // the recounting path of plan_gcb itself
      unindexed.object_node_begin.clear(), unindexed.object_nodes.clear();
      Rng rng(seed);
      for (int trial = 0; trial < 12; ++trial) {
        std::vector<std::uint8_t> covered(inst.object_count(), 0), visited(inst.nodes.size(), 0);
        const int current = static_cast<int>(rng.index(inst.nodes.size()));
        visited[current] = 1;
        for (int k = 0; k < trial; ++k) {  // some visited nodes and their coverage
          const int n = static_cast<int>(rng.index(inst.nodes.size()));
          visited[n] = 1;
          for (std::uint32_t id : inst.object_hits[n]) covered[id] = 1;
        }
        const double budget = rng.uniform(50, 600);
        const int steps = 1 + static_cast<int>(rng.index(25));
        for (double r : {1.0, 0.0, 0.5}) {  // the cached ratio, gain alone (priced lazily), a power
          const OraclePlan want = reference_gcb(inst, covered, visited, current, budget, steps, r);
          for (const ProblemInstance* in : {&inst, &unindexed}) {
            const OraclePlan got = plan_gcb(*in, covered, visited, current, budget, steps, r);
            ASSERT_EQ(got.route, want.route) << gen << " seed " << seed << " trial " << trial << " r " << r;
            ASSERT_EQ(got.gain, want.gain);
            ASSERT_EQ(got.cost, want.cost);  // exact: the same additions in the same order
          }
          ++plans;
        }
      }
    }
  }
  EXPECT_EQ(plans, 3 * 108);
}

TEST(CoverageInstance, HasTheSameCoverageAsTheFullInstance) {
  for (const char* gen : {"periphery_blocks", "poisson_disks"}) {
    GeneratorConfig g(gen);
    g.width = g.height = 120;
    auto world = std::make_shared<const World>(generate_world(g, 4));
    LaserConfig laser;
    laser.range = 40;
    const ProblemInstance full = build_instance(world, sample_nodes(*world, 80, 9), laser, "full");
    const ProblemInstance cov = build_coverage_instance(world, full.nodes, laser, "coverage", full.distances);
    EXPECT_EQ(cov.object_hits, full.object_hits) << gen;
    EXPECT_EQ(cov.object_cells, full.object_cells);
    EXPECT_EQ(cov.coverable, full.coverable);
    EXPECT_EQ(cov.object_node_begin, full.object_node_begin);
    EXPECT_EQ(cov.object_nodes, full.object_nodes);
    EXPECT_TRUE(cov.views.empty());
  }
}

}  // namespace
}  // namespace explore

namespace explore {
namespace {

/// The start state of an instance: the start's objects covered, the start visited.
struct StartState {
  std::vector<std::uint8_t> covered, visited;
  explicit StartState(const ProblemInstance& inst) : covered(inst.object_count(), 0), visited(inst.nodes.size(), 0) {
    for (std::uint32_t id : inst.object_hits[0]) covered[id] = 1;
    visited[0] = 1;
  }
};

double route_length(const ProblemInstance& inst, const std::vector<int>& route) {
  return path_length(0, route, [&](int a, int b) { return inst.distance(a, b); });
}

/// A plan is what its route says and respects B and T, with distinct unvisited nodes.
void expect_valid_plan(const ProblemInstance& inst, const OraclePlan& plan, double budget, int steps,
                       const char* what) {
  ASSERT_LE(static_cast<int>(plan.route.size()), steps) << what;
  ASSERT_LE(route_length(inst, plan.route), budget) << what;
  ASSERT_EQ(plan.gain, coverage_of(inst, plan.route)) << what;
  std::vector<int> sorted = plan.route;
  std::sort(sorted.begin(), sorted.end());
  ASSERT_TRUE(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end()) << what << ": a node twice";
  ASSERT_TRUE(sorted.empty() || sorted.front() > 0) << what << ": the start node planned";
}

TEST(ExactOracle, EqualsBruteForceEnumerationOnTinyInstances) {
  int instances = 0, gcb_below = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const ProblemInstance inst = tiny_instance(seed, 8);  // the start and 7 others: every subset and order
    const StartState s(inst);
    for (const auto& [budget, steps] : {std::pair{20.0, 3}, std::pair{45.0, 4}, std::pair{1e9, 7}}) {
      const std::size_t want = brute_force_best(inst, budget, steps);
      const ExactPlan exact = plan_exact(inst, s.covered, s.visited, 0, budget, steps, 0);
      ASSERT_TRUE(exact.proven_optimal);
      ASSERT_EQ(exact.plan.gain, want) << "seed " << seed << " budget " << budget << " steps " << steps;
      expect_valid_plan(inst, exact.plan, budget, steps, "exact");
      ASSERT_NEAR(exact.plan.cost, route_length(inst, exact.plan.route), 1e-12);
      const OraclePlan oracle = plan_oracle(inst, s.covered, s.visited, 0, budget, steps, OracleConfig{});
      ASSERT_LE(oracle.gain, want);
      gcb_below += plan_gcb(inst, s.covered, s.visited, 0, budget, steps).gain < want;
      ++instances;
    }
  }
  EXPECT_EQ(instances, 60);
  EXPECT_GT(gcb_below, 0) << "the instances should include some where GCB alone misses the optimum";
}

TEST(ExactOracle, ATimeLimitMarksTheResultNotProven) {
  const ProblemInstance inst = tiny_instance(3, 60);
  const StartState s(inst);
  // A search this size does not finish in a microsecond; the best route so far is still valid.
  const ExactPlan cut = plan_exact(inst, s.covered, s.visited, 0, 1e9, 8, 1e-6);
  EXPECT_FALSE(cut.proven_optimal);
  expect_valid_plan(inst, cut.plan, 1e9, 8, "cut short");
}

TEST(ExactOracle, RefusesTooManyCandidates) {
  const ProblemInstance inst = tiny_instance(2, 200);
  const StartState s(inst);
  EXPECT_THROW(plan_exact(inst, s.covered, s.visited, 0, 1e9, 4, 0), InputError);
}

TEST(OracleFamily, ChosenPlanIsNeverBelowAnyMemberAndLocalSearchNeverHurts) {
  int plans = 0, improved = 0;
  for (const char* gen : {"periphery_blocks", "parallel_lines", "block_world"}) {
    GeneratorConfig g(gen);
    g.width = g.height = 150;
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      auto world = std::make_shared<const World>(generate_world(g, seed));
      LaserConfig laser;
      laser.range = 30;
      const ProblemInstance inst = build_instance(world, sample_nodes(*world, 100, seed + 20), laser, "family");
      Rng rng(seed * 7);
      for (int trial = 0; trial < 8; ++trial) {
        const StartState s(inst);
        const double budget = rng.uniform(40, 600);
        const int steps = 1 + static_cast<int>(rng.index(20));
        for (LocalSearch mode : {LocalSearch::None, LocalSearch::Best, LocalSearch::Each}) {
          OracleConfig config;
          config.local_search = mode;
          const OraclePlan chosen = plan_oracle(inst, s.covered, s.visited, 0, budget, steps, config);
          expect_valid_plan(inst, chosen, budget, steps, "chosen");
          for (double r : config.exponents) {
            const OraclePlan member = plan_gcb(inst, s.covered, s.visited, 0, budget, steps, r);
            expect_valid_plan(inst, member, budget, steps, "member");
            ASSERT_GE(chosen.gain, member.gain) << gen << " r " << r;
            if (mode != LocalSearch::None) continue;
            const OraclePlan better = improve_plan(inst, s.covered, s.visited, 0, budget, steps, member);
            expect_valid_plan(inst, better, budget, steps, "improved");
            ASSERT_GE(better.gain, member.gain) << "local search lowered the gain";
            improved += better.gain > member.gain;
          }
          ++plans;
        }
      }
    }
  }
  EXPECT_EQ(plans, 216);
  EXPECT_GT(improved, 0) << "local search should improve some plans";
}

TEST(OracleFamily, ExponentOneWithoutLocalSearchIsGcb) {
  const ProblemInstance inst = tiny_instance(4, 40);
  const StartState s(inst);
  OracleConfig gcb;
  gcb.exponents = {1.0};
  gcb.local_search = LocalSearch::None;
  const OraclePlan a = plan_oracle(inst, s.covered, s.visited, 0, 80, 6, gcb);
  const OraclePlan b = plan_gcb(inst, s.covered, s.visited, 0, 80, 6);
  EXPECT_EQ(a.route, b.route);
  EXPECT_EQ(a.cost, b.cost);
}

}  // namespace
}  // namespace explore
