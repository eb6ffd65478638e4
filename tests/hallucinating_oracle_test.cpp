// The hallucinating oracle (policy/hallucinating_oracle.h): its likelihoods, its weights and its
// choices, in 2D and 3D, and its determinism on 1 and 2 threads (MPI: tests/mpi_test.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numeric>

#include "explore/episode/episode.h"
#include "explore/eval/evaluate.h"
#include "explore/eval/prior_pool.h"
#include "explore/experiment/config_tree.h"
#include "explore/experiment/experiment.h"
#include "explore/oracle/oracle.h"
#include "explore/policy/hallucinating_oracle.h"
#include "explore/policy/oracle_policy.h"
#include "explore/world/generator.h"
#include "explore/experiment/standard_policies.h"

namespace explore {
namespace {

struct Truth {
  std::shared_ptr<const World> truth;
  ProblemInstance instance;
  EpisodeConfig episode;
};

/// The small 2D setting of these tests: 120 x 120 periphery_blocks worlds seen by a 35 m laser.
GeneratorConfig small_blocks() {
  GeneratorConfig g("periphery_blocks");
  g.width = g.height = 120;
  return g;
}
const LaserConfig kLaser{90, 64, 35};

/// `count` worlds of the same distribution, from seeds first_seed, first_seed + 1, ...
std::vector<std::shared_ptr<const World>> other_worlds(std::uint64_t first_seed, std::uint64_t count) {
  std::vector<std::shared_ptr<const World>> worlds;
  for (std::uint64_t k = 0; k < count; ++k)
    worlds.push_back(std::make_shared<const World>(generate_world(small_blocks(), first_seed + k)));
  return worlds;
}

Truth setup_2d(std::uint64_t seed, int nodes = 60) {
  Truth s{std::make_shared<const World>(generate_world(small_blocks(), seed)), {}, {}};
  s.instance = build_instance(s.truth, sample_nodes(*s.truth, nodes, seed + 100), kLaser, "truth");
  s.episode.budget = 500;
  s.episode.horizon = 8;
  return s;
}

std::shared_ptr<const HallucinationPool> pool_of(const SensorConfig& sensor,
                                                 std::vector<std::shared_ptr<const World>> worlds) {
  auto pool = std::make_shared<HallucinationPool>();
  pool->sensor = sensor;
  pool->oracle.replan = false;  // the training labels' default
  pool->groups.push_back({worlds.front()->geometry, std::move(worlds)});
  return pool;
}

/// argmax over feasible actions of the clairvoyant Q^{π_OR} in the true instance (ties: lowest index).
int clairvoyant_argmax_q(const Episode& ep, const std::vector<int>& feasible, const OracleConfig& oracle) {
  int best = -1;
  std::size_t best_gain = 0;
  for (int a : feasible) {
    const std::size_t q = oracle_q_gain(ep.instance, ep.coverage.covered(), ep.visited, ep.current(), ep.config.budget,
                                        ep.cost, ep.config.horizon - ep.step, a, oracle);
    if (best < 0 || q > best_gain) best = a, best_gain = q;
  }
  return best;
}

HallucinationSettings reweight_posterior() {
  HallucinationSettings h;
  h.posterior = Posterior::Reweight;
  return h;
}

HallucinationSettings composite_posterior() {
  HallucinationSettings h;
  h.posterior = Posterior::Composite;
  return h;
}

class EveryPosterior : public ::testing::TestWithParam<Posterior> {
 protected:
  HallucinationSettings settings() const {
    HallucinationSettings h;
    h.posterior = GetParam();
    return h;
  }
};
INSTANTIATE_TEST_SUITE_P(HallucinatingOracle, EveryPosterior,
                         ::testing::Values(Posterior::Reweight, Posterior::Composite),
                         [](const auto& info) { return std::string(posterior_name(info.param)); });

TEST(RayLikelihood, CountsAgreeingAndDisagreeingCells) {
  World w;
  w.geometry.width = 6, w.geometry.height = 1;
  w.cells.assign(6, CellState::Free);
  NodeView v;  // one ray crossing cells 0..3 free and hitting cell 4
  v.cells = explore::RayCells({0, 1, 2, 3, 4, 5}, {0, 6});
  v.ray_hit = {4};
  const double eps = 0.1;
  // No object at 4 in w: four agreeing free cells, one disagreeing hit.
  EXPECT_DOUBLE_EQ(ray_log_likelihood(v, w, eps), 4 * std::log1p(-eps) + std::log(eps));
  w.cells[4] = CellState::Occupied;
  EXPECT_DOUBLE_EQ(ray_log_likelihood(v, w, eps), 5 * std::log1p(-eps));
  w.cells[1] = CellState::Occupied;  // an object where the ray went through
  EXPECT_DOUBLE_EQ(ray_log_likelihood(v, w, eps), 4 * std::log1p(-eps) + std::log(eps));
  v.ray_hit = {6};  // max range: every cell crossed, no hit cell (cell 5 and 4 now count as crossed)
  EXPECT_DOUBLE_EQ(ray_log_likelihood(v, w, eps), 4 * std::log1p(-eps) + 2 * std::log(eps));
}

TEST(RayLikelihood, OverUniqueCellsACellCrossedByTwoRaysCountsOnce) {
  World w;
  w.geometry.width = 6, w.geometry.height = 1;
  w.cells.assign(6, CellState::Free);
  w.cells[1] = CellState::Occupied;  // an object where both rays went through
  NodeView v;                        // two rays over cells 0..3, both hitting cell 3
  v.cells = explore::RayCells({0, 1, 2, 3, 0, 1, 2, 3}, {0, 4, 8});
  v.ray_hit = {3, 7};
  const double eps = 0.1, agree = std::log1p(-eps), disagree = std::log(eps);
  EXPECT_DOUBLE_EQ(ray_log_likelihood(v, w, eps), 2 * (2 * agree + 2 * disagree)) << "per ray: cells 1 and 3 twice";
  EXPECT_DOUBLE_EQ(view_log_likelihood(v, w, eps), 2 * agree + 2 * disagree) << "unique: cells 0, 2 agree; 1, 3 not";
}

TEST(HallucinatingOracle, ATemperatureDividesTheLogWeights) {
  Truth s = setup_2d(4);
  const auto pool = pool_of(SensorConfig(kLaser), other_worlds(1000, 4));
  auto log_weights_after_two_steps = [&](double temperature, bool unique) {
    HallucinationSettings h = reweight_posterior();
    h.temperature = temperature, h.unique_cells = unique;
    HallucinatingOraclePolicy policy(pool, h);
    Episode ep(s.instance, s.episode);
    Rng rng(1);
    ep.apply(ep.feasible_actions().front());
    policy.select(ep, ep.feasible_actions(), rng);
    return policy.log_weights();
  };
  for (bool unique : {false, true}) {
    const auto plain = log_weights_after_two_steps(1.0, unique), soft = log_weights_after_two_steps(4.0, unique);
    ASSERT_EQ(plain.size(), soft.size());
    for (std::size_t k = 0; k < plain.size(); ++k) EXPECT_NEAR(soft[k], plain[k] / 4.0, 1e-9 * std::abs(plain[k]));
  }
  const auto per_ray = log_weights_after_two_steps(1.0, false), unique = log_weights_after_two_steps(1.0, true);
  EXPECT_GT(unique[0], per_ray[0]) << "fewer cells, so fewer nats against each world";
}

TEST(Weights, SumToOneAndNeverUnderflowToNan) {
  double ess = 0;
  const auto w = normalised_weights({-1e6, -1e6 - 3, -2e6}, &ess);
  EXPECT_NEAR(std::accumulate(w.begin(), w.end(), 0.0), 1.0, 1e-12);
  for (double x : w) EXPECT_FALSE(std::isnan(x));
  EXPECT_GT(w[0], w[1]);
  EXPECT_GE(ess, 1.0);
  EXPECT_LE(ess, 3.0);
}

TEST_P(EveryPosterior, WithTheTrueWorldAsItsOnlyPriorItPlansInTheTruthAndChoosesTheClairvoyantArgmaxQ) {
  for (std::uint64_t seed : {1, 2, 3}) {
    Truth s = setup_2d(seed);
    const auto sensor_pool = pool_of(SensorConfig(kLaser), {s.truth});
    HallucinatingOraclePolicy policy(sensor_pool, settings());
    OracleArgmaxQPolicy argmax_q(sensor_pool->oracle);
    Episode ep(s.instance, s.episode);
    Rng rng(1);
    int steps = 0;
    while (ep.step < s.episode.horizon) {
      const auto feasible = ep.feasible_actions();
      if (feasible.empty()) break;
      const int a = policy.select(ep, feasible, rng);
      EXPECT_EQ(a, clairvoyant_argmax_q(ep, feasible, sensor_pool->oracle)) << "seed " << seed << " step " << ep.step;
      EXPECT_EQ(a, argmax_q.select(ep, feasible, rng)) << "oracle_argmax_q is the same decision rule";
      EXPECT_EQ(policy.sample(0)->cells, s.truth->cells) << "a composite of the truth is the truth";
      ASSERT_EQ(policy.weights().size(), 1u);
      EXPECT_EQ(policy.weights()[0], 1.0);
      ep.apply(a);
      ++steps;
    }
    EXPECT_GE(steps, 3);
  }
}

TEST(HallucinatingOracle, WorldsThatContradictTheMeasurementsLoseWeight) {
  Truth s = setup_2d(4);
  std::vector<std::shared_ptr<const World>> worlds = other_worlds(1000, 5);
  worlds.insert(worlds.begin() + 2, s.truth);  // the true world hides among them, at index 2
  auto pool = pool_of(SensorConfig(kLaser), worlds);
  HallucinatingOraclePolicy policy(pool, reweight_posterior());
  Episode ep(s.instance, s.episode);
  Rng rng(1);
  std::vector<double> wrong_mass;
  while (ep.step < s.episode.horizon) {
    const auto feasible = ep.feasible_actions();
    if (feasible.empty()) break;
    const int a = policy.select(ep, feasible, rng);
    const auto& w = policy.weights();
    EXPECT_NEAR(std::accumulate(w.begin(), w.end(), 0.0), 1.0, 1e-12);
    for (double l : policy.log_weights()) EXPECT_TRUE(std::isfinite(l)) << "ε keeps every world possible";
    wrong_mass.push_back(1.0 - w[2]);
    ep.apply(a);
  }
  ASSERT_GE(wrong_mass.size(), 3u);
  for (std::size_t t = 1; t < wrong_mass.size(); ++t)
    EXPECT_LE(wrong_mass[t], wrong_mass[t - 1] + 1e-12)
        << "the true world never loses weight to worlds the rays contradict";
  EXPECT_LT(wrong_mass.back(), 1e-6);
  const auto d = policy.diagnostics();
  ASSERT_EQ(d.size(), 4u);
  EXPECT_EQ(d[0].first, "ess");
  EXPECT_EQ(d[0].second.size(), wrong_mass.size());
  EXPECT_NEAR(d[0].second.back(), 1.0, 1e-6);
}

/// The hallucinating oracle's choices on `instance`, and every cell its visited nodes measured.
std::vector<int> hallucinated_choices(const ProblemInstance& instance, const EpisodeConfig& cfg,
                                      const std::shared_ptr<const HallucinationPool>& pool,
                                      std::vector<std::uint8_t>* seen, const HallucinationSettings& settings = {}) {
  HallucinatingOraclePolicy policy(pool, settings);
  Episode ep(instance, cfg);
  Rng rng(1);
  std::vector<int> choices;
  auto mark = [&](int node) {
    if (seen)
      instance.views[static_cast<std::size_t>(node)].for_each_measured([&](std::uint32_t c) { (*seen)[c] = 1; },
                                                                       [&](std::uint32_t c) { (*seen)[c] = 1; });
  };
  mark(0);
  while (ep.step < cfg.horizon) {
    const auto feasible = ep.feasible_actions();
    if (feasible.empty()) break;
    const int a = policy.select(ep, feasible, rng);
    choices.push_back(a);
    ep.apply(a);
    mark(a);
  }
  return choices;
}

TEST_P(EveryPosterior, ItsChoicesDoNotChangeWhenCellsTheRobotNeverObservedChange) {
  for (std::uint64_t seed : {6, 7}) {
    Truth s = setup_2d(seed);
    const auto pool = pool_of(SensorConfig(kLaser), other_worlds(3000, 6));
    std::vector<std::uint8_t> seen(s.truth->cells.size(), 0);
    const std::vector<int> want = hallucinated_choices(s.instance, s.episode, pool, &seen, settings());
    ASSERT_GE(want.size(), 3u);
    // Another truth: every cell never measured flips between free and occupied (the nodes' own cells
    // stay free, so that every node is still a pose in free space).
    World other = *s.truth;
    std::vector<std::uint8_t> keep = seen;
    for (const Pose& p : s.instance.nodes) {
      int cx = 0, cy = 0;
      ASSERT_TRUE(other.geometry.cell_of(p.x, p.y, cx, cy));
      keep[other.geometry.index(cx, cy)] = 1;
    }
    std::size_t flipped = 0;
    for (std::size_t c = 0; c < other.cells.size(); ++c) {
      if (keep[c]) continue;
      if (other.cells[c] == CellState::Free)
        other.cells[c] = CellState::Occupied, ++flipped;
      else if (other.cells[c] == CellState::Occupied)
        other.cells[c] = CellState::Free, ++flipped;
    }
    ASSERT_GT(flipped, other.cells.size() / 4) << "most of the world was never observed";
    const ProblemInstance changed =
        build_instance(std::make_shared<const World>(std::move(other)), s.instance.nodes, kLaser, "changed");
    EXPECT_EQ(hallucinated_choices(changed, s.episode, pool, nullptr, settings()), want) << "seed " << seed;
  }
}

/// Checks that composite `sample` holds every cell the episode's path observed as observed and the
/// prior's state elsewhere; returns how many cells differ from the prior.
std::size_t expect_agrees_with_observations(const World& sample, const World& prior, const Episode& ep) {
  std::vector<std::uint8_t> observed(sample.cells.size(), 0);
  for (int node : ep.path)
    ep.instance.views[static_cast<std::size_t>(node)].for_each_measured(
        [&](std::uint32_t c) {
          observed[c] = 1;
          EXPECT_EQ(sample.cells[c], CellState::Free) << c;
        },
        [&](std::uint32_t c) {
          observed[c] = 1;
          EXPECT_EQ(sample.cells[c], CellState::Occupied) << c;
        });
  std::size_t changed = 0;
  for (std::size_t c = 0; c < sample.cells.size(); ++c) {
    if (!observed[c]) {
      EXPECT_EQ(sample.cells[c], prior.cells[c]) << "an unobserved cell keeps the prior's state";
    }
    changed += sample.cells[c] != prior.cells[c];
  }
  return changed;
}

TEST(HallucinatingOracle, ACompositeSampleAgreesWithEveryObservedCellAndIsTheSameAsOneBuiltAfresh) {
  Truth s = setup_2d(8);
  const auto pool = pool_of(SensorConfig(kLaser), other_worlds(4000, 4));
  HallucinatingOraclePolicy policy(pool, composite_posterior());
  Episode ep(s.instance, s.episode);
  Rng rng(1);
  std::size_t changed_cells = 0;
  while (ep.step < s.episode.horizon) {
    const auto feasible = ep.feasible_actions();
    if (feasible.empty()) break;
    const int a = policy.select(ep, feasible, rng);
    for (std::size_t k = 0; k < 4; ++k) {
      changed_cells += expect_agrees_with_observations(*policy.sample(k), *pool->groups[0].worlds[k], ep);
      EXPECT_EQ(policy.weights()[k], 0.25) << "every composite sample agrees with the history: equal weights";
    }
    // The values come from the completed worlds as if built from scratch (the incremental recasts
    // miss no changed view).
    std::vector<double> want(feasible.size(), 0.0);
    for (std::size_t k = 0; k < 4; ++k) {
      const ProblemInstance fresh =
          build_coverage_instance(policy.sample(k), s.instance.nodes, kLaser, "fresh", s.instance.distances);
      std::vector<std::uint8_t> covered(fresh.object_count(), 0);
      for (int node : ep.path) cover_node(fresh, covered, node);
      for (std::size_t j = 0; j < feasible.size(); ++j)
        want[j] += 0.25 *
                   static_cast<double>(oracle_q_gain(fresh, covered, ep.visited, ep.current(), ep.config.budget,
                                                     ep.cost, ep.config.horizon - ep.step, feasible[j], pool->oracle)) /
                   static_cast<double>(fresh.coverable);
    }
    ASSERT_EQ(policy.values().size(), want.size());
    for (std::size_t j = 0; j < want.size(); ++j) EXPECT_NEAR(policy.values()[j], want[j], 1e-12) << "action " << j;
    ep.apply(a);
  }
  EXPECT_GT(changed_cells, 0u) << "the observations contradicted the prior worlds somewhere";
}

TEST_P(EveryPosterior, ThePosteriorMeasureIsPerfectForTheTrueWorldAndWorseForOthers) {
  Truth s = setup_2d(9);
  auto measure = [&](std::vector<std::shared_ptr<const World>> worlds) {
    HallucinatingOraclePolicy policy(pool_of(SensorConfig(kLaser), std::move(worlds)), settings());
    Episode ep(s.instance, s.episode);
    Rng rng(1);
    while (ep.step < s.episode.horizon) {
      const auto feasible = ep.feasible_actions();
      if (feasible.empty()) break;
      ep.apply(policy.select(ep, feasible, rng));
    }
    const auto d = policy.diagnostics();
    EXPECT_EQ(d[2].first, "posterior_log_loss");
    EXPECT_EQ(d[3].first, "posterior_accuracy");
    EXPECT_EQ(d[2].second.size(), static_cast<std::size_t>(ep.step));
    return std::make_pair(d[2].second, d[3].second);
  };
  const auto [loss, accuracy] = measure({s.truth});
  for (double l : loss) EXPECT_NEAR(l, -std::log1p(-HallucinatingOraclePolicy::kMinPredicted), 1e-12);
  for (double a : accuracy) EXPECT_EQ(a, 1.0);
  const auto [other_loss, other_accuracy] = measure(other_worlds(5000, 4));
  ASSERT_FALSE(other_loss.empty());
  EXPECT_GT(other_loss.front(), loss.front());
  EXPECT_LT(other_accuracy.front(), 1.0);
  EXPECT_GT(other_accuracy.front(), 0.5) << "most unobserved cells are free in both";
}

TEST(HallucinatingOracle, TopKValuesOnlyTheHeaviestWorlds) {
  Truth s = setup_2d(5);
  auto pool = pool_of(SensorConfig(kLaser), other_worlds(2000, 6));
  HallucinationSettings top = reweight_posterior();
  top.top_k = 2;
  HallucinatingOraclePolicy policy(pool, top);
  Episode ep(s.instance, s.episode);
  Rng rng(1);
  policy.select(ep, ep.feasible_actions(), rng);
  EXPECT_EQ(policy.diagnostics()[1].second.back(), 2.0);
}

TEST(HallucinatingOracle, Works3DWithTheDepthCamera) {
  GeneratorConfig g("office_desk");
  auto truth = std::make_shared<const World>(generate_world(g, 3));
  CameraConfig cam;
  cam.stride = 16;  // few rays: a fast test
  ViewSamplingConfig views;
  ProblemInstance inst = build_instance(truth, sample_nodes(*truth, 12, 5, std::nullopt, views), cam, "desk");
  std::vector<std::shared_ptr<const World>> worlds = {std::make_shared<const World>(generate_world(g, 40)), truth};
  auto pool = pool_of(SensorConfig(cam), worlds);
  HallucinatingOraclePolicy policy(pool, reweight_posterior());
  EpisodeConfig ec;
  ec.budget = 8, ec.horizon = 4;
  Episode ep(inst, ec);
  Rng rng(1);
  while (ep.step < ec.horizon) {
    const auto feasible = ep.feasible_actions();
    if (feasible.empty()) break;
    const int a = policy.select(ep, feasible, rng);
    ASSERT_TRUE(std::binary_search(feasible.begin(), feasible.end(), a));
    ep.apply(a);
  }
  EXPECT_GT(policy.weights()[1], 0.99) << "the true desk explains the depth images";
}

TEST(HallucinatingOracle, CompositeWorks3DAndItsSamplesAgreeWithTheDepthImages) {
  GeneratorConfig g("office_desk");
  auto truth = std::make_shared<const World>(generate_world(g, 3));
  CameraConfig cam;
  cam.stride = 16;
  ProblemInstance inst =
      build_instance(truth, sample_nodes(*truth, 12, 5, std::nullopt, ViewSamplingConfig{}), cam, "desk");
  auto pool = pool_of(SensorConfig(cam), {std::make_shared<const World>(generate_world(g, 40)),
                                          std::make_shared<const World>(generate_world(g, 41))});
  HallucinatingOraclePolicy policy(pool, composite_posterior());
  EpisodeConfig ec;
  ec.budget = 8, ec.horizon = 4;
  Episode ep(inst, ec);
  Rng rng(1);
  std::size_t changed = 0;
  while (ep.step < ec.horizon) {
    const auto feasible = ep.feasible_actions();
    if (feasible.empty()) break;
    const int a = policy.select(ep, feasible, rng);
    ASSERT_TRUE(std::binary_search(feasible.begin(), feasible.end(), a));
    for (std::size_t k = 0; k < 2; ++k)
      changed += expect_agrees_with_observations(*policy.sample(k), *pool->groups[0].worlds[k], ep);
    ep.apply(a);
  }
  EXPECT_GE(ep.step, 2);
  EXPECT_GT(changed, 0u) << "the depth images contradicted the other desks somewhere";
}

TEST_P(EveryPosterior, EvaluationIsTheSameOnOneAndTwoThreads) {
  auto run = [](int threads, int inner) {  // GetParam() is static: nothing to capture
    ConfigTree t = ConfigTree::from_string(R"(seed: 5
budget: 300
horizon: 5
nodes: 40
world: {generator: block_world, width: 80, height: 80}
sensor: {range: 25, rays: 32}
eval: {worlds: 2, node_sets: 2}
policies: [hallucinating_oracle]
hallucinating_oracle: {pool_size: 6}
)",
                                           "test");
    t.apply_override("threads=" + std::to_string(threads));
    t.apply_override("hallucinating_oracle.threads=" + std::to_string(inner));
    t.apply_override(std::string("hallucinating_oracle.posterior=") + posterior_name(GetParam()));
    ExperimentConfig c = read_experiment(t, explore::standard_policies());
    EXPECT_EQ(c.policy.hallucination.posterior, GetParam());
    return evaluate(c);
  };
  const Evaluation a = run(1, 1), b = run(2, 2);
  EXPECT_EQ(a.policies[0].paths, b.policies[0].paths);
  EXPECT_EQ(a.policies[0].episodes, b.policies[0].episodes);
  EXPECT_EQ(a.policies[0].diagnostics, b.policies[0].diagnostics);
}

TEST(PriorPool, WorldsComeFromThePriorStreamAndLieInTheEvaluatedGrid) {
  ConfigTree t = ConfigTree::from_string(R"(world: {generator: poisson_disks, width: 90, height: 70}
policies: [hallucinating_oracle]
hallucinating_oracle: {pool_size: 3}
)",
                                         "test");
  const ExperimentConfig c = read_experiment(t, explore::standard_policies());
  auto worlds = build_worlds(c);
  const auto pool = build_prior_pool(c, worlds);
  ASSERT_EQ(pool->groups.size(), 1u);
  ASSERT_EQ(pool->groups[0].worlds.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    const World& w = *pool->groups[0].worlds[k];
    EXPECT_EQ(w.geometry.width, 90);
    EXPECT_EQ(w.geometry.height, 70);
    EXPECT_EQ(w.cells, generate_world(c.world.generator, stream_world_seed(c.seed, Stream::Prior, k)).cells);
    for (const auto& e : worlds) EXPECT_NE(w.cells, e->cells) << "a prior world must not be an evaluated one";
  }
}

}  // namespace
}  // namespace explore
