// Travel planned on the robot's belief (travel.known: belief, world/geodesic.h, Episode::apply): the
// search over any traversable mask against a heap Dijkstra, the drive that bumps and replans, running out
// of budget on the way, and the config keys in a whole evaluation.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "explore/error.h"
#include "explore/core/rng.h"
#include "explore/episode/policy.h"
#include "explore/eval/episode_trace.h"
#include "explore/eval/episodes.h"
#include "explore/episode/episode.h"
#include "explore/experiment/experiment.h"
#include "explore/experiment/instances.h"
#include "explore/learn/features.h"
#include "explore/learn/trainer.h"
#include "explore/planner.h"
#include "explore/policy/frontier.h"
#include "explore/world/geodesic.h"
#include "explore/experiment/standard_policies.h"
#include "test_util.h"

namespace {

using explore::CellState;
using explore::Pose;
using explore::World;

TEST(BeliefTravel, CellCostsAndRoutesEqualAHeapDijkstraOnRandomMasks) {
  explore::Rng rng(11);
  explore::GridGeometry g;
  g.width = 23;
  g.height = 17;
  g.resolution = 0.25;
  for (int trial = 0; trial < 30; ++trial) {
    std::vector<std::uint8_t> open(g.size());
    for (auto& c : open) c = rng.uniform() < 0.3 ? 0 : 1;
    const auto from = static_cast<std::uint32_t>(rng.index(g.size()));
    std::vector<std::uint32_t> to;
    for (int k = 0; k < 12; ++k) to.push_back(static_cast<std::uint32_t>(rng.index(g.size())));
    const double limit = trial % 3 == 0 ? INFINITY : 2.0 + 0.1 * trial;
    explore::TravelGrid grid(g, open);
    const std::vector<double> costs = grid.costs(from, to, limit);
    const std::vector<double> expected = explore_test::heap_dijkstra_2d(
        g.width, g.height, [&](int x, int y) { return open[static_cast<std::size_t>(y * g.width + x)] != 0; },
        static_cast<int>(from));
    for (std::size_t k = 0; k < to.size(); ++k) {
      const double want = expected[to[k]] * g.resolution;
      if (to[k] != from && (!open[to[k]] || std::isinf(want) || !(want <= limit))) {
        EXPECT_TRUE(std::isinf(costs[k])) << "trial " << trial << " target " << k;
        continue;
      }
      EXPECT_NEAR(costs[k], want, 1e-9) << "trial " << trial << " target " << k;
      // The route is made of steps between neighbouring open cells whose lengths add up to the cost exactly.
      const std::vector<std::uint32_t> route = grid.route(from, to[k], limit);
      ASSERT_FALSE(route.empty());
      EXPECT_EQ(route.front(), from);
      EXPECT_EQ(route.back(), to[k]);
      double length = 0;
      std::vector<std::uint32_t> passed;
      for (std::size_t s = 1; s < route.size(); ++s) {
        length += explore::step_cells(g, route[s - 1], route[s], passed);
        for (std::uint32_t c : passed) EXPECT_TRUE(open[c]);
      }
      EXPECT_EQ(length * g.resolution, costs[k]);
    }
  }
}

/// A width x height plane (dims 2) or width x height x depth block (dims 3) of 0.1 m cells.
explore::GridGeometry small_grid(int dims, int width, int height, int depth) {
  explore::GridGeometry g;
  g.width = width;
  g.height = height;
  g.depth = dims == 3 ? depth : 1;
  g.dims = dims;
  g.resolution = 0.1;
  return g;
}

/// Every cell index of `g`, in order.
std::vector<std::uint32_t> every_cell(const explore::GridGeometry& g) {
  std::vector<std::uint32_t> cells(g.size());
  for (std::uint32_t c = 0; c < g.size(); ++c) cells[c] = c;
  return cells;
}

TEST(BeliefTravel, ChangingCellsOneByOneEqualsBuildingTheGridAfresh) {
  // Cells opened and closed one at a time give the same costs as a grid built from the final mask, on
  // a plane and in voxels, searched again after each change (each search resets the last one's cells).
  explore::Rng rng(5);
  for (int dims : {2, 3}) {
    const explore::GridGeometry g = small_grid(dims, 14, 11, 6);
    std::vector<std::uint8_t> open(g.size(), 1);
    explore::TravelGrid grid(g, open);
    const std::vector<std::uint32_t> to = every_cell(g);
    for (int change = 0; change < 60; ++change) {
      const auto c = static_cast<std::uint32_t>(rng.index(g.size()));
      open[c] = rng.uniform() < 0.6 ? 0 : 1;
      grid.set_open(c, open[c] != 0);
      EXPECT_EQ(grid.open(c), open[c] != 0);
      const auto from = static_cast<std::uint32_t>(rng.index(g.size()));
      explore::TravelGrid fresh(g, open);
      ASSERT_EQ(grid.costs(from, to, INFINITY), fresh.costs(from, to, INFINITY)) << dims << "D, change " << change;
    }
  }
}

TEST(BeliefTravel, InflatedCellsMarkedOneByOneEqualBuildingTheGridAfresh) {
  // travel.inflation: a cell is open only where no untraversable cell lies within the radius. Marking
  // cells one at a time (set_traversable) gives the open cells and costs of a grid built from the final
  // mask, on a plane and in voxels; and an open cell is never within the radius of an untraversable one.
  explore::Rng rng(7);
  for (int dims : {2, 3}) {
    const explore::GridGeometry g = small_grid(dims, 16, 13, 7);
    const double inflation = 0.25;  // 2.5 cells: a disc of radius 2 cells around each
    std::vector<std::uint8_t> traversable(g.size(), 1);
    explore::TravelGrid grid(g, traversable, inflation);
    const std::vector<std::uint32_t> to = every_cell(g);
    for (int change = 0; change < 40; ++change) {
      const auto c = static_cast<std::uint32_t>(rng.index(g.size()));
      traversable[c] = rng.uniform() < 0.7 ? 0 : 1;
      grid.set_traversable(c, traversable[c] != 0);
      const explore::TravelGrid fresh(g, traversable, inflation);
      for (std::uint32_t k = 0; k < g.size(); ++k) ASSERT_EQ(grid.open(k), fresh.open(k)) << dims << "D, cell " << k;
      const auto from = static_cast<std::uint32_t>(rng.index(g.size()));
      explore::TravelGrid fresh_search = fresh;
      ASSERT_EQ(grid.costs(from, to, INFINITY), fresh_search.costs(from, to, INFINITY))
          << dims << "D, change " << change;
    }
    for (std::uint32_t a = 0; a < g.size(); ++a) {
      if (!grid.open(a)) continue;
      int ax, ay, az;
      g.coords(a, ax, ay, az);
      for (std::uint32_t b = 0; b < g.size(); ++b) {
        if (traversable[b]) continue;
        int bx, by, bz;
        g.coords(b, bx, by, bz);
        ASSERT_GT(
            std::sqrt(double((ax - bx) * (ax - bx) + (ay - by) * (ay - by) + (az - bz) * (az - bz))) * g.resolution,
            inflation)
            << "open cell " << a << " within the radius of " << b;
      }
    }
  }
}

TEST(BeliefTravel, AssigningAWholeMaskEqualsBuildingTheGridAfresh) {
  // assign_traversable (a whole new belief, the online planner's set_belief) leaves the grid a fresh one
  // built from the mask would be: open cells and costs, with and without a footprint, on a plane and in
  // voxels, after masks that change many cells and masks that change few.
  explore::Rng rng(9);
  for (int dims : {2, 3})
    for (double inflation : {0.0, 0.25}) {
      const explore::GridGeometry g = small_grid(dims, 15, 12, 6);
      std::vector<std::uint8_t> mask(g.size(), 1);
      explore::TravelGrid grid(g, mask, inflation);
      const std::vector<std::uint32_t> to = every_cell(g);
      for (int change = 0; change < 12; ++change) {
        const double flip = change % 2 == 0 ? 0.3 : 0.02;
        for (auto& c : mask)
          if (rng.uniform() < flip) c = c ? 0 : 1;
        grid.assign_traversable(mask);
        explore::TravelGrid fresh(g, mask, inflation);
        for (std::uint32_t k = 0; k < g.size(); ++k)
          ASSERT_EQ(grid.open(k), fresh.open(k)) << dims << "D, inflation " << inflation << ", cell " << k;
        const auto from = static_cast<std::uint32_t>(rng.index(g.size()));
        ASSERT_EQ(grid.costs(from, to, INFINITY), fresh.costs(from, to, INFINITY))
            << dims << "D, inflation " << inflation << ", change " << change;
      }
    }
}

TEST(BeliefTravel, AnInflatedRobotFitsThroughADoorOnlyWhereItIsWideEnough) {
  // A wall across a 21 x 11 plane (x = 10) with a door of 5 cells (y = 3..7): the door's middle cell is
  // 3 cells from the jambs, so a radius of 2.5 cells passes and one of 3.5 does not.
  explore::GridGeometry g;
  g.width = 21;
  g.height = 11;
  g.resolution = 1.0;
  std::vector<std::uint8_t> traversable(g.size(), 1);
  for (int y = 0; y < g.height; ++y)
    if (y < 3 || y > 7) traversable[g.index(10, y, 0)] = 0;
  const std::uint32_t from = g.index(2, 5, 0), to = g.index(18, 5, 0);
  explore::TravelGrid narrow(g, traversable, 2.5);
  const std::vector<std::uint32_t> route = narrow.route(from, to, INFINITY);
  ASSERT_FALSE(route.empty());
  for (std::uint32_t c : route) {
    int cx, cy, cz;
    g.coords(c, cx, cy, cz);
    for (int y = 0; y < g.height; ++y) {
      if (!traversable[g.index(10, y, 0)]) {
        EXPECT_GT(std::hypot(cx - 10, cy - y), 2.5) << "route cell " << cx << "," << cy;
      }
    }
  }
  explore::TravelGrid wide(g, traversable, 3.5);
  EXPECT_TRUE(wide.route(from, to, INFINITY).empty());
  EXPECT_EQ(wide.costs(from, {to}, INFINITY)[0], INFINITY);
}

/// 30 x 20 cells of 1 m, a wall at x = 15 with a door of 5 cells (y = 8..12), an object beside the start.
std::shared_ptr<const World> door_world() {
  World world;
  world.geometry.width = 30;
  world.geometry.height = 20;
  world.cells.assign(world.geometry.size(), CellState::Free);
  for (int y = 0; y < 20; ++y)
    if (y < 8 || y > 12) world.cells[world.geometry.index(15, y)] = CellState::Occupied;
  world.cells[world.geometry.index(5, 5)] = CellState::Occupied;
  world.source = "door";
  return std::make_shared<const World>(world);
}

TEST(BeliefTravel, AFootprintKeepsEveryDriveClearOfTheWallsOnTruthAndOnBelief) {
  // travel.inflation = 1.5 m on 1 m cells: the robot's centre keeps more than 1.5 m from every wall
  // cell, so only the door's middle three rows let it through; the truth's distance table goes round
  // through them, and a robot driving on its belief (a laser too short to see the wall) bumps, learns
  // and drives through them too, never nearer a wall than its radius.
  const double radius = 1.5;
  const auto world = door_world();
  const World fits = explore::inflate_obstacles(*world, radius);
  EXPECT_EQ(fits.at(15, 8), CellState::Occupied);  // 1 m from the jamb at y = 7
  EXPECT_EQ(fits.at(15, 9), CellState::Free);      // 2 m from it
  EXPECT_EQ(fits.at(14, 3), CellState::Occupied);
  explore::LaserConfig laser;
  laser.range = 3.0;
  laser.rays = 32;
  laser.fov_deg = 360;
  const std::vector<Pose> nodes = {{5.5, 2.5, 0}, {25.5, 2.5, 0}};
  const auto point = explore::build_instance(world, nodes, laser, "door", explore::TravelCost::Geodesic, 1);
  const auto robot = explore::build_instance(world, nodes, laser, "door", explore::TravelCost::Geodesic, 1, &fits);
  EXPECT_GT(robot.distance(0, 1), point.distance(0, 1));      // the door's edge rows are out of reach
  EXPECT_GT(robot.distance(0, 1), 2 * std::hypot(9.5, 6.5));  // to the door's middle rows (y >= 9) and back

  explore::EpisodeConfig cfg;
  cfg.budget = INFINITY;
  cfg.travel_known = explore::TravelKnown::Belief;
  cfg.travel_inflation = radius;
  explore::Episode ep(robot, cfg);
  ASSERT_EQ(ep.feasible_actions(), std::vector<int>({1}));
  ep.apply(1);
  ASSERT_FALSE(ep.stranded);
  EXPECT_EQ(ep.current(), 1);
  EXPECT_GE(ep.cost, robot.distance(0, 1) - 1e-9);  // no shorter than the truth's way for its footprint
  ASSERT_EQ(ep.routes.size(), 1u);
  bool through_door = false;
  for (const Pose& p : ep.routes[0]) {
    int cx, cy;
    ASSERT_TRUE(world->geometry.cell_of(p.x, p.y, cx, cy));
    for (int y = 0; y < world->geometry.height; ++y)
      for (int x = 0; x < world->geometry.width; ++x)
        if (world->at(x, y) != CellState::Free) {
          ASSERT_GT(std::hypot(cx - x, cy - y), radius)
              << "route cell " << cx << "," << cy << " near " << x << "," << y;
        }
    through_door |= cx == 15 && cy >= 9 && cy <= 11;
  }
  EXPECT_TRUE(through_door);
}

TEST(BeliefTravel, RoutesAreShortestInVoxelsAndOnPlanesWithEveryStepOpen) {
  // The route search (A*) against the cost search (Dijkstra) on random masks: the same length bit for
  // bit, in 2D and 3D, on open and cluttered grids, and nothing where the cost search finds nothing.
  explore::Rng rng(23);
  for (int dims : {2, 3}) {
    explore::GridGeometry g;
    g.width = dims == 3 ? 12 : 40;
    g.height = dims == 3 ? 10 : 31;
    g.depth = dims == 3 ? 8 : 1;
    g.dims = dims;
    g.resolution = 0.05;
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<std::uint8_t> open(g.size());
      const double closed = trial % 2 == 0 ? 0.05 : 0.35;
      for (auto& c : open) c = rng.uniform() < closed ? 0 : 1;
      explore::TravelGrid grid(g, open);
      const auto from = static_cast<std::uint32_t>(rng.index(g.size()));
      for (int k = 0; k < 10; ++k) {
        const auto to = static_cast<std::uint32_t>(rng.index(g.size()));
        const double limit = k % 2 == 0 ? INFINITY : 0.4;
        const double cost = grid.costs(from, {to}, limit)[0];
        const std::vector<std::uint32_t> route = grid.route(from, to, limit);
        if (std::isinf(cost)) {
          EXPECT_TRUE(route.empty()) << dims << "D trial " << trial << " target " << k;
          continue;
        }
        ASSERT_FALSE(route.empty()) << dims << "D trial " << trial << " target " << k;
        double length = 0;
        std::vector<std::uint32_t> passed;
        for (std::size_t s = 1; s < route.size(); ++s) {
          length += explore::step_cells(g, route[s - 1], route[s], passed);
          for (std::uint32_t c : passed) EXPECT_TRUE(open[c]);
        }
        EXPECT_EQ(length * g.resolution, cost) << dims << "D trial " << trial << " target " << k;
      }
    }
  }
}

/// 20 x 10 cells of 1 m, a wall at x = 10 with a door in the top row, an object to see near the start.
std::shared_ptr<const World> walled_world() {
  World world;
  world.geometry.width = 20;
  world.geometry.height = 10;
  world.cells.assign(world.geometry.size(), CellState::Free);
  for (int y = 0; y < 9; ++y) world.cells[world.geometry.index(10, y)] = CellState::Occupied;
  world.cells[world.geometry.index(6, 2)] = CellState::Occupied;  // seen from the start
  world.source = "wall";
  return std::make_shared<const World>(world);
}

/// A laser too short to see the wall from the start: the belief thinks the way straight across is open.
explore::ProblemInstance walled_instance() {
  explore::LaserConfig laser;
  laser.range = 3.0;
  laser.rays = 32;
  laser.fov_deg = 360;
  const std::vector<Pose> nodes = {{5.5, 0.5, 0}, {15.5, 0.5, 0}, {5.5, 8.5, 0}};
  return explore::build_instance(walled_world(), nodes, laser, "wall", explore::TravelCost::Geodesic, 1);
}

TEST(BeliefTravel, TheRobotBumpsIntoTheUnseenWallAndDrivesThroughTheDoor) {
  const explore::ProblemInstance inst = walled_instance();
  explore::EpisodeConfig cfg;
  cfg.budget = INFINITY;
  cfg.travel_known = explore::TravelKnown::Belief;
  explore::Episode ep(inst, cfg);
  const double planned = ep.travel_cost(1), truth = inst.distance(0, 1);
  EXPECT_DOUBLE_EQ(planned, 10.0);  // straight across, through the wall it has not seen
  EXPECT_GT(truth, 18.0);
  ASSERT_EQ(ep.feasible_actions(), std::vector<int>({1, 2}));
  ep.apply(1);
  EXPECT_FALSE(ep.stranded);
  EXPECT_EQ(ep.current(), 1);
  // It drove further than the true shortest way (it learned of the wall only on contact), on free cells.
  EXPECT_GE(ep.cost, truth);
  ASSERT_EQ(ep.routes.size(), 1u);
  const std::vector<Pose>& route = ep.routes[0];
  EXPECT_EQ(route.front().x, inst.nodes[0].x);
  EXPECT_EQ(route.back().x, inst.nodes[1].x);
  double length = 0;
  bool through_door = false;
  for (std::size_t k = 1; k < route.size(); ++k) {
    int cx, cy, px, py;
    ASSERT_TRUE(inst.world->geometry.cell_of(route[k].x, route[k].y, cx, cy));
    ASSERT_TRUE(inst.world->geometry.cell_of(route[k - 1].x, route[k - 1].y, px, py));
    EXPECT_EQ(inst.world->at(cx, cy), CellState::Free);
    EXPECT_LE(std::abs(cx - px), 1);
    EXPECT_LE(std::abs(cy - py), 1);
    length += std::hypot(cx - px, cy - py);
    through_door |= cx == 10 && cy == 9;
  }
  EXPECT_TRUE(through_door);
  EXPECT_NEAR(length, ep.cost, 1e-9);  // the cost is what it drove (cell centres; the nodes are at centres)
  // Back to node 2 the robot now plans around what it bumped into and what it saw at node 1.
  EXPECT_GE(ep.travel_cost(2), inst.distance(1, 2));
}

TEST(BeliefTravel, TheWayFeaturesSeeTheUnseenWallAndTheFrontier) {
  // Features 20-23 (learn/features.h) on the walled world: from the start the belief route to node 1 runs
  // straight across, through the wall not yet seen (a detour of 1, mostly through unknown cells), while
  // the floor plan's route goes round by the door; each feature is 0 unless asked for.
  using explore::feature_index;
  explore::LaserConfig laser;
  laser.range = 3.0;
  laser.rays = 32;
  laser.fov_deg = 360;
  // walled_instance's nodes and a fourth, 4 m from the start: only its rays reach the scanned disc's edge.
  const std::vector<Pose> nodes = {{5.5, 0.5, 0}, {15.5, 0.5, 0}, {5.5, 8.5, 0}, {5.5, 4.5, 0}};
  const explore::ProblemInstance inst =
      explore::build_instance(walled_world(), nodes, laser, "wall", explore::TravelCost::Geodesic, 1);
  const int detour = feature_index("route_detour"), unknown = feature_index("route_unknown_share"),
            frontier = feature_index("frontier_distance"), faced = feature_index("frontier_faced");
  ASSERT_GE(detour, 0);
  explore::FeatureMask asked;
  for (int f : {detour, unknown, frontier, faced}) asked.on[static_cast<std::size_t>(f)] = true;
  for (const auto known : {explore::TravelKnown::Belief, explore::TravelKnown::Truth}) {
    explore::EpisodeConfig cfg;
    cfg.budget = 100;
    cfg.travel_known = known;
    explore::Episode ep(inst, cfg);
    const std::vector<int> feasible = ep.feasible_actions();
    ASSERT_EQ(feasible, std::vector<int>({1, 2, 3}));
    const auto f = explore::compute_features(ep, feasible, asked);
    const auto none = explore::compute_features(ep, feasible, explore::FeatureMask::legacy16());
    for (int k : {detour, unknown, frontier, faced}) EXPECT_EQ(none[0][static_cast<std::size_t>(k)], 0.0f);
    if (known == explore::TravelKnown::Belief)
      EXPECT_FLOAT_EQ(f[0][static_cast<std::size_t>(detour)], 1.0f);  // 10 m on the belief, 10 m straight
    else
      EXPECT_FLOAT_EQ(f[0][static_cast<std::size_t>(detour)], static_cast<float>(inst.distance(0, 1) / 10.0));
    const std::vector<double> shares = ep.unknown_route_shares(feasible);
    for (std::size_t i = 0; i < 2; ++i) {
      // The laser reaches 3 m: most of the 10 m way to node 1 is unknown, none of it measured beyond.
      EXPECT_GT(shares[i], 0.5);
      EXPECT_LE(shares[i], 1.0);
      EXPECT_FLOAT_EQ(f[i][static_cast<std::size_t>(unknown)], static_cast<float>(shares[i]));
    }
    // The nearest frontier cell by brute force over find_frontiers' cells, scaled by S = min(B, T · diagonal).
    const explore::GridGeometry& g = inst.world->geometry;
    const double scale = std::min(cfg.budget, cfg.horizon * g.diagonal());
    for (std::size_t i = 0; i < 3; ++i) {
      const Pose& v = inst.nodes[static_cast<std::size_t>(feasible[i])];
      double nearest = INFINITY;
      for (const explore::Frontier& fr : explore::find_frontiers(ep.belief, inst.nodes[0], 0.0))
        for (std::uint32_t c : fr.free_side) {
          int cx, cy, cz;
          g.coords(c, cx, cy, cz);
          nearest = std::min(nearest, std::hypot(g.cell_center_x(cx) - v.x, g.cell_center_y(cy) - v.y));
        }
      ASSERT_TRUE(std::isfinite(nearest));
      EXPECT_GT(nearest, 0.5);  // every node lies beyond the scanned disc
      EXPECT_FLOAT_EQ(f[i][static_cast<std::size_t>(frontier)], static_cast<float>(nearest / scale));
      if (feasible[i] == 3)
        EXPECT_GT(f[i][static_cast<std::size_t>(faced)], 0.0f) << "node 3 looks at the disc's edge";
      else
        EXPECT_EQ(f[i][static_cast<std::size_t>(faced)], 0.0f) << "node " << feasible[i] << " is out of reach of it";
    }
  }
  // After the drive the robot knows the wall it bumped into: the belief route to node 2 goes round it.
  explore::EpisodeConfig cfg;
  cfg.budget = INFINITY;
  cfg.travel_known = explore::TravelKnown::Belief;
  explore::Episode ep(inst, cfg);
  ep.apply(1);
  const auto after = explore::compute_features(ep, {2}, asked);  // node 2, behind the wall
  EXPECT_GT(after[0][static_cast<std::size_t>(detour)], 1.0f);
}

TEST(BeliefTravel, TheOnlinePlannerAnswersTheSameOnAnyThreadCount) {
  // PlannerConfig::threads casts the candidates' views and walks their gains side by side: every
  // candidate, score, metric and route is the same on 1, 2 and 5 threads, with straight lines and with
  // routes on the belief, over several decisions.
  explore::OccupancyGridMap map;
  map.width = map.height = 160;
  map.resolution = 0.1;
  map.data.assign(160 * 160, -1);
  for (int y = 0; y < 160; ++y)
    for (int x = 0; x < 90; ++x) {
      const bool wall = (x % 30 == 0 && (y % 30) / 10 != 1) || (y % 30 == 0 && (x % 30) / 10 != 1);
      map.data[static_cast<std::size_t>(y) * 160 + x] = static_cast<std::int8_t>(wall ? 100 : 0);
    }
  for (const auto known : {explore::TravelKnown::Truth, explore::TravelKnown::Belief}) {
    std::vector<std::vector<explore::ViewChoice>> answers;
    for (int threads : {1, 2, 5}) {
      explore::PlannerConfig c;
      c.grid.width = c.grid.height = 160;
      c.grid.resolution = 0.1;
      c.sensor.laser.range = 4;
      c.sensor.laser.rays = 32;
      c.episode.budget = 60;
      c.episode.horizon = 6;
      c.episode.travel_known = known;
      c.policy = "unobserved_voxel";
      c.threads = threads;
      explore::Planner planner(c);
      planner.set_belief(map);
      planner.sample_candidates(120, 3);
      Pose at{1.5, 1.5, 0.0};
      double travelled = 0;
      std::vector<explore::ViewChoice> run;
      for (int step = 0; step < 4; ++step) {
        const explore::ViewChoice v = planner.next_view(at, 60 - travelled, 6 - step, travelled);
        ASSERT_GE(v.index, 0);
        run.push_back(v);
        travelled += explore::distance(at, v.pose);
        at = v.pose;
      }
      answers.push_back(run);
    }
    for (std::size_t t = 1; t < answers.size(); ++t)
      for (std::size_t step = 0; step < answers[0].size(); ++step) {
        const explore::ViewChoice &a = answers[0][step], &b = answers[t][step];
        EXPECT_EQ(a.index, b.index) << "step " << step;
        EXPECT_EQ(a.feasible, b.feasible);
        EXPECT_EQ(a.metrics, b.metrics);
        ASSERT_EQ(a.scores.size(), b.scores.size());
        for (std::size_t k = 0; k < a.scores.size(); ++k)
          EXPECT_TRUE(a.scores[k] == b.scores[k] || (std::isnan(a.scores[k]) && std::isnan(b.scores[k])));
        ASSERT_EQ(a.route.size(), b.route.size());
        for (std::size_t k = 0; k < a.route.size(); ++k)
          EXPECT_TRUE(a.route[k].x == b.route[k].x && a.route[k].y == b.route[k].y);
      }
  }
  explore::PlannerConfig bad;
  bad.grid.width = bad.grid.height = 10;
  bad.threads = -1;
  try {
    explore::Planner refused(bad);
    FAIL() << "threads -1 accepted";
  } catch (const explore::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("threads"), std::string::npos) << e.what();
  }
}

TEST(BeliefTravel, OutOfBudgetOnTheWayTheRobotIsStranded) {
  const explore::ProblemInstance inst = walled_instance();
  explore::EpisodeConfig cfg;
  cfg.budget = 14.0;  // enough for the 10 m it plans, not for the 18+ m around the wall
  cfg.travel_known = explore::TravelKnown::Belief;
  explore::Episode ep(inst, cfg);
  ASSERT_EQ(ep.feasible_actions(), std::vector<int>({1, 2}));
  EXPECT_EQ(ep.apply(1), 0.0);
  EXPECT_TRUE(ep.stranded);
  EXPECT_EQ(ep.path, std::vector<int>({0}));
  EXPECT_EQ(ep.step, 1);
  EXPECT_LE(ep.cost, cfg.budget);
  EXPECT_GT(ep.cost, 0.0);
  EXPECT_TRUE(ep.feasible_actions().empty());
  ASSERT_EQ(ep.routes.size(), 1u);  // drawn up to where it stopped
  EXPECT_GT(ep.routes[0].size(), 1u);
  // With the truth's floor plan the same budget does not even admit node 1.
  cfg.travel_known = explore::TravelKnown::Truth;
  explore::Episode told(inst, cfg);
  EXPECT_EQ(told.feasible_actions(), std::vector<int>({2}));
}

TEST(BeliefTravel, TheOraclesLabelPricesTheDriveOnTheBelief) {
  // Node 1 lies behind a wall the robot has not seen: 10 m on its belief, 18+ m around the wall. With
  // B = 14 it is feasible on the belief, and the drive strands the robot: the label is 0, which is
  // what choosing it is worth. Labelling leaves the state as it was.
  World world = *walled_world();
  world.cells[world.geometry.index(16, 2)] = CellState::Occupied;  // something for node 1 to see
  explore::LaserConfig laser;
  laser.range = 3.0, laser.rays = 32, laser.fov_deg = 360;
  const explore::ProblemInstance inst =
      explore::build_instance(std::make_shared<const World>(world), {{5.5, 0.5, 0}, {15.5, 0.5, 0}, {5.5, 8.5, 0}},
                              laser, "wall", explore::TravelCost::Geodesic, 1);
  explore::EpisodeConfig cfg;
  cfg.budget = INFINITY;
  cfg.horizon = 3;
  {  // with budget enough for the detour, node 1 is worth what it sees
    cfg.travel_known = explore::TravelKnown::Belief;
    explore::Episode rich(inst, cfg);
    EXPECT_GT(explore::oracle_q_label(rich, 1, explore::OracleConfig{}), 0.0);
  }
  cfg.budget = 14.0;
  cfg.travel_known = explore::TravelKnown::Belief;
  explore::Episode ep(inst, cfg);
  ASSERT_EQ(ep.feasible_actions(), std::vector<int>({1, 2}));
  const explore::OracleConfig oracle;
  EXPECT_EQ(explore::oracle_q_label(ep, 1, oracle), 0.0);
  const double to_2 = explore::oracle_q_label(ep, 2, oracle);
  EXPECT_GE(to_2, 0.0);
  EXPECT_EQ(ep.path, std::vector<int>({0}));
  EXPECT_EQ(ep.cost, 0.0);
  EXPECT_FALSE(ep.stranded);
  // The same state with travel on the truth: node 1 is out of reach, node 2 valued by the oracle alone,
  // the same here, since the way to node 2 crosses no unseen wall.
  cfg.travel_known = explore::TravelKnown::Truth;
  explore::Episode told(inst, cfg);
  ASSERT_EQ(told.feasible_actions(), std::vector<int>({2}));
  EXPECT_DOUBLE_EQ(explore::oracle_q_label(told, 2, oracle), to_2);
}

TEST(BeliefTravel, AStrandedEpisodeRunsToItsHorizonAndItsTraceEndsAtItsLastScan) {
  // The robot heads for node 1 behind the wall with too little budget: it is stranded on its way, the
  // episode goes on to its horizon sensing nothing, and the HTML trace shows the episode up to its last
  // scan (one route and one decision per step of the path), as the page's reader requires.
  const explore::ProblemInstance inst = walled_instance();
  explore::ExperimentConfig config;
  config.episode.budget = 14.0;
  config.episode.horizon = 4;
  config.episode.travel_known = explore::TravelKnown::Belief;
  config.travel = explore::TravelCost::Geodesic;
  config.sensor.laser.range = 3.0;
  config.sensor.laser.rays = 32;
  config.sensor.laser.fov_deg = 360;
  struct LowestIndex : explore::Policy {  // drives for node 1, the lowest feasible index
    std::string name() const override { return "lowest_index"; }
    int select(const explore::Episode&, const std::vector<int>& feasible, explore::Rng&) override {
      return feasible.front();
    }
  } policy;
  explore::EpisodeTrace trace(inst, config);
  const explore::EpisodeResult result = explore::run_episode(inst, policy, config.episode, 1, {}, &trace);
  EXPECT_EQ(result.path, std::vector<int>({0}));
  EXPECT_TRUE(result.stranded);  // counted in results.json's `stranded` and marked in episodes.jsonl
  ASSERT_EQ(result.cumulative_cost.size(), 4u);
  EXPECT_GT(result.cumulative_cost[0], 0.0);
  EXPECT_LE(result.cumulative_cost[0], 14.0);
  EXPECT_EQ(result.cumulative_cost[3], result.cumulative_cost[0]);
  EXPECT_EQ(result.cumulative_reward[3], 0.0);
  ASSERT_EQ(result.routes.size(), 1u);  // the episode's own record keeps the stopped route
  explore::EpisodeRecord record;
  record.policy = "lowest_index";
  const nlohmann::json j = trace.to_json(record, result, 0, 0);
  EXPECT_EQ(j.at("routes").size(), 0u);
  EXPECT_EQ(j.at("decisions").size(), 0u);
  EXPECT_EQ(j.at("states").size(), 1u);
}

TEST(BeliefTravel, WhereNothingBlocksTheWayBeliefAndTruthCostTheSame) {
  // An open room with one object that the start scan sees: every node's belief cost equals the true
  // geodesic one (the unknown cells are all free), and so does the charged cost, step by step.
  World world;
  world.geometry.width = 30;
  world.geometry.height = 30;
  world.geometry.resolution = 0.5;
  world.cells.assign(world.geometry.size(), CellState::Free);
  world.cells[world.geometry.index(8, 6)] = CellState::Occupied;  // straight ahead of the start: seen at once
  world.source = "room";
  auto shared = std::make_shared<const World>(world);
  explore::Rng rng(3);
  std::vector<Pose> nodes = {{3.25, 3.25, 0.0}};
  while (nodes.size() < 25) {
    const Pose p{rng.uniform() * 15, rng.uniform() * 15, rng.uniform() * 6.28};
    int cx, cy;
    if (world.geometry.cell_of(p.x, p.y, cx, cy) && world.at(cx, cy) == CellState::Free) nodes.push_back(p);
  }
  explore::LaserConfig laser;
  laser.range = 4.0;
  const explore::ProblemInstance inst =
      explore::build_instance(shared, nodes, laser, "room", explore::TravelCost::Geodesic, 1);
  explore::EpisodeConfig cfg;
  cfg.budget = 60;
  cfg.travel_known = explore::TravelKnown::Belief;
  explore::Episode ep(inst, cfg);
  explore::EpisodeConfig told_cfg = cfg;
  told_cfg.travel_known = explore::TravelKnown::Truth;
  explore::Episode told(inst, told_cfg);
  for (int step = 0; step < 6; ++step) {
    const std::vector<int> feasible = ep.feasible_actions();
    ASSERT_EQ(feasible, told.feasible_actions());
    if (feasible.empty()) break;
    for (int a : feasible) EXPECT_EQ(ep.travel_cost(a), inst.distance(ep.current(), a)) << "node " << a;
    const int a = feasible[static_cast<std::size_t>(step) % feasible.size()];
    EXPECT_EQ(ep.apply(a), told.apply(a));
    EXPECT_EQ(ep.cost, told.cost);
  }
}

explore::ExperimentConfig read(const std::string& yaml) {
  explore::ConfigTree t = explore::ConfigTree::from_string(yaml, "travel.yaml");
  return explore::read_experiment(t, explore::standard_policies());
}

TEST(BeliefTravel, ConfigKeys) {
  const std::string map = "world: {maps: [a.pgm], resolution: 0.05}\n";
  // A robot in a building it has not seen: belief by default with geodesic travel on imported maps and
  // generated buildings; the paper's worlds and straight lines keep the truth.
  EXPECT_EQ(read(map).episode.travel_known, explore::TravelKnown::Belief);
  EXPECT_EQ(read(map + "travel: {known: truth}\n").episode.travel_known, explore::TravelKnown::Truth);
  EXPECT_EQ(read(map + "travel: {cost: euclidean}\n").episode.travel_known, explore::TravelKnown::Truth);
  EXPECT_EQ(read("world: {generator: floor_plan}\ntravel: {cost: geodesic}\n").episode.travel_known,
            explore::TravelKnown::Belief);
  EXPECT_EQ(read("world: {generator: floor_plan}\n").episode.travel_known, explore::TravelKnown::Truth);
  EXPECT_EQ(read("world: {generator: block_world}\ntravel: {cost: geodesic}\n").episode.travel_known,
            explore::TravelKnown::Truth);
  explore_test::expect_input_error(
      [&] {
        read(map +
             "policies: [random, hallucinating_oracle]\nhallucinating_oracle: {prior: configs/real2d_train.yaml}\n");
      },
      "belief is the default with geodesic travel on imported maps");
  EXPECT_EQ(read(map + "travel: {known: belief}\n").episode.travel_known, explore::TravelKnown::Belief);
  explore_test::expect_input_error([&] { read(map + "travel: {known: map}\n"); },
                                   "travel.known must be truth or belief");
  explore_test::expect_input_error([&] { read(map + "travel: {known: belief, cost: euclidean}\n"); },
                                   "it needs travel.cost: geodesic, not euclidean");
  explore_test::expect_input_error([&] { read("world: {generator: block_world}\ntravel: {known: belief}\n"); },
                                   "it needs travel.cost: geodesic");
  EXPECT_EQ(read(map).episode.travel_inflation, 0.0);
  EXPECT_EQ(read(map + "travel: {known: belief, inflation: 0.3}\n").episode.travel_inflation, 0.3);
  EXPECT_EQ(read(map + "travel: {inflation: 0.3}\n").episode.travel_inflation, 0.3);  // truth travel too
  explore_test::expect_input_error([&] { read(map + "travel: {known: belief, inflation: -0.1}\n"); },
                                   "travel.inflation: must be a finite number of metres, at least 0");
  explore_test::expect_input_error([&] { read(map + "travel: {inflation: .nan}\n"); },
                                   "'travel.inflation' must be a number");
  explore_test::expect_input_error([&] { read("world: {generator: block_world}\ntravel: {inflation: 0.3}\n"); },
                                   "'travel.inflation': the robot's footprint shapes geodesic routes; it needs "
                                   "travel.cost: geodesic, not euclidean");
  explore_test::expect_input_error(
      [&] { read("world: {generator: office_desk}\ntravel: {cost: geodesic, inflation: 0.3}\n"); },
      "'travel.inflation': a footprint is supported on 2D maps only");
  explore_test::expect_input_error(
      [&] {
        read(map +
             "travel: {known: belief}\npolicies: [random, hallucinating_oracle]\n"
             "hallucinating_oracle: {prior: configs/real2d_train.yaml}\n");
      },
      "belief is not supported with hallucinating_oracle");
}

TEST(BeliefTravel, EvalOnAMapWithWallsDrivesOnFreeCellsWithinBudgetAndReplays) {
  // The map of Geodesic.EvalOnAMapWithWalls..., with a short laser so that walls are met unseen.
  explore_test::TempDir dir("belief_travel_eval");
  explore_test::write_pgm_p5(dir.file("map.pgm"), explore_test::walled_map_rows());
  const std::string config =
      "seed: 4\nbudget: 60\nhorizon: 6\nnodes: 40\nsensor: {range: 6, rays: 32}\n"
      "world: {maps: ['" +
      dir.file("map.pgm") +
      "'], resolution: 0.5}\n"
      "eval: {node_sets: 3, snapshot_steps: [3]}\ntravel: {cost: geodesic, known: belief}\n"
      "policies: [unobserved_voxel, random, oracle]\n";
  explore_test::write_text(dir.file("c.yaml"), config);
  ASSERT_EQ(explore_test::run_explore(dir, "eval --config '" + dir.file("c.yaml") + "' --episodes --threads 2 --out '" +
                                               dir.file("belief") + "'"),
            0)
      << explore_test::read_text(dir.file("err.txt"));
  ASSERT_EQ(explore_test::run_explore(dir, "replay --run '" + dir.file("belief") + "'"), 0)
      << explore_test::read_text(dir.file("err.txt"));
  EXPECT_NE(explore_test::read_text(dir.file("out.txt")).find("9 of 9 episodes reproduced exactly"), std::string::npos)
      << explore_test::read_text(dir.file("out.txt"));
  explore::ConfigTree tree = explore::ConfigTree::from_file(dir.file("c.yaml"));
  const explore::ExperimentConfig c = explore::read_experiment(tree, explore::standard_policies());
  const auto world = std::make_shared<const World>(explore::build_world(c, 0));
  int checked = 0, longer = 0;
  for (const auto& e : explore_test::read_jsonl(dir.file("belief") + "/episodes.jsonl")) {
    std::vector<Pose> nodes;
    for (const auto& v : e["nodes"]) nodes.push_back({v[0].get<double>(), v[1].get<double>(), v[2].get<double>()});
    const std::vector<double> table = explore::geodesic_distance_table(*world, nodes, 1);
    const auto& path = e["path"];
    double shortest = 0;
    for (std::size_t k = 1; k < path.size(); ++k)
      shortest += table[path[k - 1].get<std::size_t>() * nodes.size() + path[k].get<std::size_t>()];
    const double cost = e["cumulative_cost"].back().get<double>();
    EXPECT_LE(cost, 60.0);
    EXPECT_GE(cost, shortest - 1e-9);  // never shorter than the true shortest ways
    longer += cost > shortest + 1e-6;
    // Every route point lies on a free cell: the robot never drives through a wall.
    ASSERT_GE(e["routes"].size(), path.size() - 1);
    for (const auto& route : e["routes"])
      for (const auto& p : route) {
        int cx, cy;
        ASSERT_TRUE(world->geometry.cell_of(p[0].get<double>(), p[1].get<double>(), cx, cy));
        EXPECT_EQ(world->at(cx, cy), CellState::Free);
      }
    ++checked;
  }
  EXPECT_EQ(checked, 9);
  EXPECT_GT(longer, 0);  // some robot met a wall it had not seen
  // The same numbers on one thread.
  ASSERT_EQ(explore_test::run_explore(
                dir, "eval --config '" + dir.file("c.yaml") + "' --threads 1 --out '" + dir.file("one") + "'"),
            0)
      << explore_test::read_text(dir.file("err.txt"));
  const auto two = nlohmann::json::parse(explore_test::read_text(dir.file("belief") + "/results.json"));
  const auto one = nlohmann::json::parse(explore_test::read_text(dir.file("one") + "/results.json"));
  EXPECT_EQ(two["policies"], one["policies"]);
}

}  // namespace
