// Geodesic travel (world/geodesic.h): against a plain heap Dijkstra on random small grids, unreachable
// nodes, the triangle inequality, symmetry, thread counts, and travel.cost in a whole evaluation.
#include "explore/world/geodesic.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <queue>

#include "explore/error.h"
#include "explore/core/rng.h"
#include "explore/episode/episode.h"
#include "explore/experiment/experiment.h"
#include "explore/experiment/instances.h"
#include "explore/views.h"
#include "explore/experiment/standard_policies.h"
#include "test_util.h"

namespace {

using explore::CellState;
using explore::Pose;
using explore::World;

World random_grid(explore::Rng& rng, int w, int h, double blocked) {
  World world;
  world.geometry.width = w;
  world.geometry.height = h;
  world.geometry.resolution = 0.5;
  world.geometry.origin_x = -2.0;
  world.cells.resize(world.geometry.size());
  for (auto& c : world.cells) c = rng.uniform() < blocked ? CellState::Occupied : CellState::Free;
  world.source = "random grid";
  return world;
}

/// Shortest paths from cell (sx, sy) through the world's free cells, in cells (test_util.h).
std::vector<double> heap_dijkstra(const World& world, int sx, int sy) {
  const int w = world.geometry.width;
  return explore_test::heap_dijkstra_2d(
      w, world.geometry.height, [&](int x, int y) { return world.at(x, y) == CellState::Free; }, sy * w + sx);
}

TEST(Geodesic, EqualsAHeapDijkstraOnRandomGrids) {
  explore::Rng rng(17);
  int unreachable = 0, compared = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const World world =
        random_grid(rng, 6 + static_cast<int>(rng.index(20)), 5 + static_cast<int>(rng.index(18)), 0.35);
    if (world.count(CellState::Free) < 2) continue;
    const std::vector<Pose> nodes = explore::sample_nodes(world, 10, static_cast<std::uint64_t>(trial));
    const std::vector<double> table = explore::geodesic_distance_table(world, nodes, 1);
    const auto& g = world.geometry;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      int ix, iy, jx, jy;
      ASSERT_TRUE(g.cell_of(nodes[i].x, nodes[i].y, ix, iy));
      const std::vector<double> want = heap_dijkstra(world, ix, iy);
      for (std::size_t j = 0; j < nodes.size(); ++j) {
        ASSERT_TRUE(g.cell_of(nodes[j].x, nodes[j].y, jx, jy));
        const double got = table[i * nodes.size() + j];
        if (ix == jx && iy == jy) {
          EXPECT_DOUBLE_EQ(got, explore::distance(nodes[i], nodes[j]));
          continue;
        }
        const double expected = want[static_cast<std::size_t>(jy * g.width + jx)] * g.resolution;
        if (std::isinf(expected)) {
          EXPECT_TRUE(std::isinf(got)) << "trial " << trial << " " << i << " -> " << j;
          ++unreachable;
        } else {
          EXPECT_NEAR(got, expected, 1e-9 * (1 + expected)) << "trial " << trial << " " << i << " -> " << j;
          // A grid path is never shorter than the straight line between the cells' centres.
          EXPECT_GE(got + 1e-9, std::hypot((jx - ix) * g.resolution, (jy - iy) * g.resolution));
        }
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 2000);
  EXPECT_GT(unreachable, 10) << "the random grids should cut some nodes off";
}

// The router pads the world once and reuses its search state: every route it gives, in any order,
// must be geodesic_path's from a fresh search and a shortest one (its cell steps sum to the table's).
TEST(Geodesic, ARouterGivesFreshSearchesRoutesInAnyOrder) {
  explore::Rng rng(23);
  int routes = 0, unreachable = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const World world = random_grid(rng, 8 + static_cast<int>(rng.index(16)), 6 + static_cast<int>(rng.index(14)), 0.3);
    if (world.count(CellState::Free) < 2) continue;
    const std::vector<Pose> nodes = explore::sample_nodes(world, 8, static_cast<std::uint64_t>(trial));
    const std::vector<double> table = explore::geodesic_distance_table(world, nodes, 1);
    const auto& g = world.geometry;
    explore::GeodesicRouter router(world);
    for (int k = 0; k < 40; ++k) {
      const std::size_t i = rng.index(nodes.size()), j = rng.index(nodes.size());
      const std::vector<Pose> got = router.path(nodes[i], nodes[j]);
      const std::vector<Pose> fresh = explore::GeodesicRouter(world).path(nodes[i], nodes[j]);
      ASSERT_EQ(got.size(), fresh.size()) << "trial " << trial << " " << i << " -> " << j;
      for (std::size_t p = 0; p < got.size(); ++p) {
        EXPECT_EQ(got[p].x, fresh[p].x);
        EXPECT_EQ(got[p].y, fresh[p].y);
      }
      const double want = table[i * nodes.size() + j];
      if (std::isinf(want)) {
        EXPECT_TRUE(got.empty());
        ++unreachable;
        continue;
      }
      ASSERT_GE(got.size(), 2u);
      int ix, iy, jx, jy;
      ASSERT_TRUE(g.cell_of(nodes[i].x, nodes[i].y, ix, iy));
      ASSERT_TRUE(g.cell_of(nodes[j].x, nodes[j].y, jx, jy));
      if (ix == jx && iy == jy) continue;  // the same cell: {a, b}, Euclidean in the table
      std::vector<Pose> centres = {{g.cell_center_x(ix), g.cell_center_y(iy), 0.0}};
      centres.insert(centres.end(), got.begin() + 1, got.end() - 1);
      centres.push_back({g.cell_center_x(jx), g.cell_center_y(jy), 0.0});
      double length = 0;
      for (std::size_t p = 1; p < centres.size(); ++p) length += explore::distance(centres[p - 1], centres[p]);
      EXPECT_NEAR(length, want, 1e-9 * (1 + want)) << "trial " << trial << " " << i << " -> " << j;
      ++routes;
    }
  }
  EXPECT_GT(routes, 300);
  EXPECT_GT(unreachable, 5) << "the random grids should cut some nodes off";
}

/// The 3D counterpart: 26 steps, each needing every cell of its unit box beside the start free.
std::vector<double> heap_dijkstra_3d(const World& world, int sx, int sy, int sz) {
  const auto& g = world.geometry;
  auto free = [&](int x, int y, int z) { return g.contains(x, y, z) && world.at(x, y, z) == CellState::Free; };
  std::vector<double> dist(g.size(), INFINITY);
  using Item = std::pair<double, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  dist[g.index(sx, sy, sz)] = 0;
  queue.push({0.0, g.index(sx, sy, sz)});
  while (!queue.empty()) {
    const auto [d, c] = queue.top();
    queue.pop();
    if (d > dist[c]) continue;
    int x, y, z;
    g.coords(c, x, y, z);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int k = (dx != 0) + (dy != 0) + (dz != 0);
          if (k == 0) continue;
          bool clear = true;
          for (int ox = std::min(0, dx); ox <= std::max(0, dx); ++ox)
            for (int oy = std::min(0, dy); oy <= std::max(0, dy); ++oy)
              for (int oz = std::min(0, dz); oz <= std::max(0, dz); ++oz)
                if (ox != 0 || oy != 0 || oz != 0) clear &= free(x + ox, y + oy, z + oz);
          if (!clear) continue;
          const double nd = d + std::sqrt(static_cast<double>(k));
          const std::uint32_t to = g.index(x + dx, y + dy, z + dz);
          if (nd < dist[to]) dist[to] = nd, queue.push({nd, to});
        }
  }
  return dist;
}

TEST(Geodesic, EqualsAHeapDijkstraThroughFreeVoxels) {
  explore::Rng rng(23);
  int compared = 0, unreachable = 0;
  for (int trial = 0; trial < 12; ++trial) {
    World world;
    auto& g = world.geometry;
    g.width = 8 + static_cast<int>(rng.index(6)), g.height = 7 + static_cast<int>(rng.index(6));
    g.depth = 5 + static_cast<int>(rng.index(4)), g.dims = 3, g.resolution = 0.1;
    world.cells.resize(g.size());
    for (auto& c : world.cells) c = rng.uniform() < 0.45 ? CellState::Occupied : CellState::Free;
    world.source = "random voxels";
    std::vector<Pose> nodes;
    for (std::uint32_t i = 0; i < world.cells.size() && nodes.size() < 8;
         i += 1 + static_cast<std::uint32_t>(rng.index(40)))
      if (world.cells[i] == CellState::Free) {
        int x, y, z;
        g.coords(i, x, y, z);
        Pose p{g.cell_center_x(x), g.cell_center_y(y), 0.0, g.cell_center_z(z)};
        nodes.push_back(p);
      }
    const std::vector<double> table = explore::geodesic_distance_table(world, nodes, 2);
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      int ix, iy, iz, jx, jy, jz;
      ASSERT_TRUE(g.cell_of(nodes[i].x, nodes[i].y, nodes[i].z, ix, iy, iz));
      const std::vector<double> want = heap_dijkstra_3d(world, ix, iy, iz);
      for (std::size_t j = 0; j < nodes.size(); ++j) {
        if (i == j) continue;
        ASSERT_TRUE(g.cell_of(nodes[j].x, nodes[j].y, nodes[j].z, jx, jy, jz));
        const double expected = want[g.index(jx, jy, jz)] * g.resolution, got = table[i * nodes.size() + j];
        if (std::isinf(expected)) {
          EXPECT_TRUE(std::isinf(got));
          ++unreachable;
        } else {
          EXPECT_NEAR(got, expected, 1e-9 * (1 + expected)) << "trial " << trial << " " << i << " -> " << j;
        }
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 300);
  EXPECT_GT(unreachable, 0);
}

TEST(Geodesic, SymmetricTriangleInequalityAndTheSameOnTwoThreads) {
  explore::Rng rng(5);
  for (int trial = 0; trial < 10; ++trial) {
    const World world = random_grid(rng, 40, 30, 0.25);
    const std::vector<Pose> nodes = explore::sample_nodes(world, 25, static_cast<std::uint64_t>(trial));
    const std::vector<double> t1 = explore::geodesic_distance_table(world, nodes, 1);
    const std::vector<double> t2 = explore::geodesic_distance_table(world, nodes, 2);
    ASSERT_EQ(t1, t2);
    const std::size_t n = nodes.size();
    for (std::size_t a = 0; a < n; ++a) {
      EXPECT_EQ(t1[a * n + a], 0.0);
      for (std::size_t b = 0; b < n; ++b) {
        ASSERT_EQ(t1[a * n + b], t1[b * n + a]);  // bit for bit
        for (std::size_t c = 0; c < n; ++c) {
          if (std::isfinite(t1[a * n + b]) && std::isfinite(t1[b * n + c])) {
            EXPECT_LE(t1[a * n + c], t1[a * n + b] + t1[b * n + c] + 1e-9) << a << " " << b << " " << c;
          }
        }
      }
    }
  }
}

TEST(Geodesic, AWallMakesTheOtherSideInfeasibleAndTheDoorTheWay) {
  // 20 x 10 cells of 1 m; a wall at x = 10 with a door at y = 9 (the top row).
  World world;
  world.geometry.width = 20;
  world.geometry.height = 10;
  world.cells.assign(world.geometry.size(), CellState::Free);
  for (int y = 0; y < 9; ++y) world.cells[world.geometry.index(10, y)] = CellState::Occupied;
  world.source = "wall";
  const std::vector<Pose> nodes = {{5.5, 0.5, 0}, {15.5, 0.5, 0}, {5.5, 8.5, 0}};
  std::vector<double> t = explore::geodesic_distance_table(world, nodes, 1);
  // Around through the door: up 9 cells and over 10, two of the moves diagonal at best.
  EXPECT_GT(t[0 * 3 + 1], 18.0);
  EXPECT_LT(t[0 * 3 + 1], 24.0);
  EXPECT_DOUBLE_EQ(t[0 * 3 + 2], 8.0);
  // The route drawn for the step goes through the door, one cell at a time, on free cells only.
  const std::vector<Pose> route = explore::geodesic_path(world, nodes[0], nodes[1]);
  ASSERT_GE(route.size(), 3u);
  EXPECT_EQ(route.front().x, nodes[0].x);
  EXPECT_EQ(route.back().x, nodes[1].x);
  bool through_door = false;
  for (std::size_t k = 0; k < route.size(); ++k) {
    int cx, cy, px, py;
    ASSERT_TRUE(world.geometry.cell_of(route[k].x, route[k].y, cx, cy));
    EXPECT_EQ(world.at(cx, cy), CellState::Free);
    through_door |= cx == 10 && cy == 9;
    if (k > 0) {
      ASSERT_TRUE(world.geometry.cell_of(route[k - 1].x, route[k - 1].y, px, py));
      EXPECT_LE(std::abs(cx - px), 1);
      EXPECT_LE(std::abs(cy - py), 1);
    }
  }
  EXPECT_TRUE(through_door);
  world.cells[world.geometry.index(10, 9)] = CellState::Occupied;  // close the door
  EXPECT_TRUE(explore::geodesic_path(world, nodes[0], nodes[1]).empty());
  t = explore::geodesic_distance_table(world, nodes, 1);
  EXPECT_TRUE(std::isinf(t[0 * 3 + 1]));
  // In an episode the node behind the wall is never feasible, whatever the budget.
  world.cells[world.geometry.index(3, 3)] = CellState::Occupied;  // something to see
  auto shared = std::make_shared<const World>(world);
  std::vector<Pose> poses = {{5.5, 0.5, 1.5}, {15.5, 0.5, 0}, {5.5, 8.5, -1.5}};
  const explore::ProblemInstance inst =
      explore::build_instance(shared, poses, explore::LaserConfig{}, "wall", explore::TravelCost::Geodesic, 1);
  explore::EpisodeConfig cfg;
  cfg.budget = INFINITY;
  explore::Episode ep(inst, cfg);
  EXPECT_EQ(ep.feasible_actions(), std::vector<int>({2}));
  // A node on an occupied cell has no free cell to start from.
  poses[1] = {10.5, 3.5, 0};
  explore_test::expect_input_error(
      [&] { explore::build_instance(shared, poses, explore::LaserConfig{}, "wall", explore::TravelCost::Geodesic, 1); },
      "node 1 does not lie on a free cell");
}

TEST(Geodesic, TravelCostInAnExperiment) {
  auto read = [](const std::string& yaml) {
    explore::ConfigTree t = explore::ConfigTree::from_string(yaml, "travel.yaml");
    return explore::read_experiment(t, explore::standard_policies());
  };
  const std::string base =
      "seed: 2\nbudget: 150\nhorizon: 6\nnodes: 40\nworld: {generator: block_world, width: 80, height: 80}\n";
  EXPECT_EQ(read(base).travel, explore::TravelCost::Euclidean);  // the paper's setting for generated worlds
  // Imported maps and scenes are driven around walls by default; a TUM recording keeps straight lines.
  EXPECT_EQ(read("world: {maps: [a.pgm], resolution: 0.05}\n").travel, explore::TravelCost::Geodesic);
  EXPECT_EQ(read("world: {scenes: [a.ply]}\nsensor: {type: depth_camera}\n").travel, explore::TravelCost::Geodesic);
  EXPECT_EQ(read("world: {maps: [a.pgm], resolution: 0.05}\ntravel: {cost: euclidean}\n").travel,
            explore::TravelCost::Euclidean);
  const explore::ExperimentConfig geo = read(base + "travel: {cost: geodesic}\n");
  ASSERT_EQ(geo.travel, explore::TravelCost::Geodesic);
  explore_test::expect_input_error([&] { read(base + "travel: {cost: manhattan}\n"); },
                                   "travel.cost must be euclidean or geodesic");
  // Geodesic costs are never shorter than straight lines, and some pairs are longer.
  const auto world = std::make_shared<const World>(explore::build_world(geo, 0));
  const explore::ProblemInstance g = explore::build_eval_instance(geo, world, 0, 0);
  const explore::ProblemInstance e = explore::build_eval_instance(read(base), world, 0, 0);
  ASSERT_EQ(g.nodes.size(), e.nodes.size());
  std::size_t longer = 0;
  for (std::size_t a = 0; a < g.nodes.size(); ++a)
    for (std::size_t b = 0; b < g.nodes.size(); ++b) {
      EXPECT_GE(g.distance(a, b) + 0.75 * std::sqrt(2.0),
                e.distance(a, b));  // within a cell of the straight line at worst
      longer += g.distance(a, b) > e.distance(a, b) + 1.0;
    }
  EXPECT_GT(longer, 0u);
}

TEST(Geodesic, EvalOnAMapWithWallsRecordsGeodesicCostsAndReplaysThem) {
  // A 30 x 20 m map (0.5 m cells) split by a wall with one door: eval with geodesic travel, then replay.
  explore_test::TempDir dir("geodesic_eval");
  explore_test::write_pgm_p5(dir.file("map.pgm"), explore_test::walled_map_rows());
  explore_test::write_text(dir.file("c.yaml"),
                           "seed: 4\nbudget: 60\nhorizon: 6\nnodes: 40\nsensor: {range: 10, rays: 32}\n"
                           "world: {maps: ['" +
                               dir.file("map.pgm") +
                               "'], resolution: 0.5}\n"
                               "eval: {node_sets: 3, snapshot_steps: [1]}\ntravel: {cost: geodesic, known: truth}\n"
                               "policies: [unobserved_voxel, random, oracle]\n");
  ASSERT_EQ(explore_test::run_explore(
                dir, "eval --config '" + dir.file("c.yaml") + "' --episodes --out '" + dir.file("geo") + "'"),
            0)
      << explore_test::read_text(dir.file("err.txt"));
  ASSERT_EQ(explore_test::run_explore(dir, "replay --run '" + dir.file("geo") + "'"), 0)
      << explore_test::read_text(dir.file("err.txt"));
  EXPECT_NE(explore_test::read_text(dir.file("out.txt")).find("9 of 9 episodes reproduced exactly"), std::string::npos)
      << explore_test::read_text(dir.file("out.txt"));
  // Each step's cost is the geodesic table's entry, so the path never passes through the wall, and the
  // budget holds.
  explore::ConfigTree tree = explore::ConfigTree::from_file(dir.file("c.yaml"));
  const explore::ExperimentConfig config = explore::read_experiment(tree, explore::standard_policies());
  const auto world = std::make_shared<const World>(explore::build_world(config, 0));
  int checked = 0;
  for (const auto& e : explore_test::read_jsonl(dir.file("geo") + "/episodes.jsonl")) {
    std::vector<Pose> nodes;
    for (const auto& v : e["nodes"]) nodes.push_back({v[0].get<double>(), v[1].get<double>(), v[2].get<double>()});
    const std::vector<double> table = explore::geodesic_distance_table(*world, nodes, 1);
    double cost = 0;
    const auto& path = e["path"];
    for (std::size_t k = 1; k < path.size(); ++k)
      cost += table[path[k - 1].get<std::size_t>() * nodes.size() + path[k].get<std::size_t>()];
    EXPECT_DOUBLE_EQ(cost, e["cumulative_cost"].back().get<double>());
    EXPECT_LE(cost, 60.0);
    ++checked;
  }
  EXPECT_EQ(checked, 9);
}

}  // namespace
