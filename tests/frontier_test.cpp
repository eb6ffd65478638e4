// The frontier baselines (policy/frontier.h): frontier detection on hand-made beliefs, the frontier
// each rule drives to, the candidate it picks, and their config keys.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "explore/belief.h"
#include "explore/error.h"
#include "explore/core/rng.h"
#include "explore/episode/episode.h"
#include "explore/experiment/config_tree.h"
#include "explore/experiment/experiment.h"
#include "explore/policy/frontier.h"
#include "explore/policy/policy.h"
#include "explore/sensor/laser.h"
#include "explore/experiment/standard_policies.h"
#include "test_util.h"

namespace {

using explore::EvidenceGrid;
using explore::FrontierCell;
using explore::GridGeometry;
using explore::Pose;

GridGeometry plane(int w, int h) {
  GridGeometry g;
  g.width = w;
  g.height = h;
  g.resolution = 1.0;
  return g;
}

/// A belief drawn from rows of characters, rows[0] the top row: '.' measured free, '#' measured
/// occupied, '?' never measured.
EvidenceGrid belief_of(const std::vector<std::string>& rows) {
  const int h = static_cast<int>(rows.size()), w = static_cast<int>(rows[0].size());
  EvidenceGrid b(plane(w, h), explore::BeliefConfig{});
  for (int r = 0; r < h; ++r)
    for (int x = 0; x < w; ++x) {
      const std::uint32_t c = b.geometry().index(x, h - 1 - r);
      if (rows[r][x] == '.') b.set_probability(c, 0.1);
      if (rows[r][x] == '#') b.set_probability(c, 0.9);
    }
  return b;
}

Pose at(double x, double y) {
  Pose p;
  p.x = x;
  p.y = y;
  return p;
}

// Robot in the left room (x 0-4); the wall at x = 5 has a door at y = 4-5 with the unknown beyond it;
// an unknown pocket of 2 cells inside the room at y = 8, a lone unknown cell at (1, 1), and a free
// cell at (15, 5) that no free path from the robot reaches.
const std::vector<std::string> kRoom = {
    ".....#??????????????",  // y = 9
    "..??.#??????????????",  // y = 8
    ".....#??????????????",  // y = 7
    ".....#??????????????",  // y = 6
    "......??????????????",  // y = 5: the door
    "......??????????????",  // y = 4: the door
    ".....#??????????????",  // y = 3
    ".....#??????????????",  // y = 2
    ".?...#??????????????",  // y = 1
    ".....#?????????.????",  // y = 0
};

TEST(Frontier, CellsAreUnknownUntilMeasuredThenFreeOrOccupiedBySideOfThePrior) {
  EvidenceGrid b(plane(4, 1), explore::BeliefConfig{});
  b.set_probability(1, 0.45);  // one pass-through: the belief says unknown (free below 0.2), a SLAM map free
  b.set_probability(2, 0.55);
  b.set_probability(3, 0.5);  // back at the prior exactly: as if never measured
  EXPECT_EQ(explore::frontier_class(b, 0), FrontierCell::Unknown);
  EXPECT_EQ(explore::frontier_class(b, 1), FrontierCell::Free);
  EXPECT_EQ(explore::frontier_class(b, 2), FrontierCell::Occupied);
  EXPECT_EQ(explore::frontier_class(b, 3), FrontierCell::Unknown);
}

TEST(Frontier, FindsTheGroupsReachableThroughFreeSpaceAndDropsSmallOnes) {
  const EvidenceGrid b = belief_of(kRoom);
  const GridGeometry& g = b.geometry();
  const std::vector<explore::Frontier> all = explore::find_frontiers(b, at(1.5, 4.5), 0.75);
  ASSERT_EQ(all.size(), 3u) << "door, pocket, lone cell; not the unreachable free cell's ring";
  std::set<std::vector<std::uint32_t>> groups;
  for (const auto& f : all) {
    std::vector<std::uint32_t> cells = f.cells;
    std::sort(cells.begin(), cells.end());
    groups.insert(cells);
  }
  // The door's frontier is the whole unknown column beside the door's free cells, grown through corners
  // over unknown cells that have a free face neighbour: (6, 4) and (6, 5) only.
  std::vector<std::uint32_t> door{g.index(6, 4), g.index(6, 5)};
  std::vector<std::uint32_t> pocket{g.index(2, 8), g.index(3, 8)};
  std::vector<std::uint32_t> lone{g.index(1, 1)};
  std::sort(door.begin(), door.end());
  std::sort(pocket.begin(), pocket.end());
  EXPECT_TRUE(groups.count(door));
  EXPECT_TRUE(groups.count(pocket));
  EXPECT_TRUE(groups.count(lone));
  for (const auto& f : all) {
    if (f.cells.size() != 2 || (f.cells[0] != door[0] && f.cells[0] != door[1])) continue;
    EXPECT_DOUBLE_EQ(f.centroid[0], 6.5);
    EXPECT_DOUBLE_EQ(f.centroid[1], 5.0);
    EXPECT_DOUBLE_EQ(f.min_distance, 5.0);  // (1.5, 4.5) to the centre of (6, 4)
    EXPECT_DOUBLE_EQ(f.closest[0], 6.5);
    EXPECT_DOUBLE_EQ(f.closest[1], 4.5);
    const std::set<std::uint32_t> free_side(f.free_side.begin(), f.free_side.end());
    EXPECT_EQ(free_side, (std::set<std::uint32_t>{g.index(5, 4), g.index(5, 5)}));
  }
  EXPECT_EQ(explore::find_frontiers(b, at(1.5, 4.5), 1.5).size(), 2u) << "min_size 1.5 m drops the lone cell";
  EXPECT_TRUE(explore::find_frontiers(b, at(1.5, 4.5), 2.5).empty());
  EXPECT_TRUE(explore::find_frontiers(b, at(-3, 4), 0.75).empty()) << "a robot outside the grid sees none";
}

TEST(Frontier, StartsFromTheNearestFreeCellWhenTheRobotsCellIsNotFree) {
  const EvidenceGrid b = belief_of({"?....", "?????"});
  const auto all = explore::find_frontiers(b, at(0.5, 0.5), 0.75);  // the robot on an unknown cell
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(all[0].cells.size(), 5u) << "the bottom row but its first cell, and the top-left cell";
}

TEST(Frontier, NearestIsMeasuredThroughKnownFreeSpaceNotInAStraightLine) {
  // The pocket at the top right is 3 m from the robot in a straight line but behind a wall; the
  // frontier down the corridor is farther in a straight line and nearer to drive to.
  const EvidenceGrid b = belief_of({
      "...#??",  // y = 3
      "...#.?",  // y = 2
      "...#..",  // y = 1
      "......",  // y = 0
  });
  std::uint32_t cell;
  double distance;
  ASSERT_TRUE(explore::nearest_frontier_cell(b, at(2.5, 3.5), 0.75, cell, distance));
  const GridGeometry& g = b.geometry();
  int x, y, z;
  g.coords(cell, x, y, z);
  // Free cells with an unknown face neighbour: (4, 2) (beside (4, 3) and (5, 2)), (5, 1) (beside (5, 2)).
  EXPECT_TRUE((x == 4 && y == 2) || (x == 5 && y == 1)) << x << "," << y;
  EXPECT_GT(distance, std::hypot(4.5 - 2.5, 2.5 - 3.5)) << "the drive goes round the wall";
  EXPECT_FALSE(explore::nearest_frontier_cell(belief_of({"...", "..."}), at(0.5, 0.5), 0.75, cell, distance))
      << "a belief with nothing unknown has no frontier";
}

TEST(Frontier, WorksOnVoxelsToo) {
  GridGeometry g;
  g.width = g.height = g.depth = 4;
  g.dims = 3;
  EvidenceGrid b(g, explore::BeliefConfig{});
  for (int z = 0; z < 4; ++z)
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 2; ++x) b.set_probability(g.index(x, y, z), 0.1);  // the half x < 2 is free
  Pose robot;
  robot.x = robot.y = robot.z = 0.5;
  const auto all = explore::find_frontiers(b, robot, 0.75);
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(all[0].cells.size(), 16u) << "the plane x = 2, one group through edges and corners";
  EXPECT_DOUBLE_EQ(all[0].centroid[0], 2.5);
  EXPECT_DOUBLE_EQ(all[0].centroid[2], 2.0);
}

/// An instance on the room of kRoom (every cell free in the truth but one object to see, so F(V) > 0)
/// with the robot at node 0 and the candidates `nodes`.
explore::ProblemInstance room_instance(const std::vector<Pose>& nodes) {
  auto world = explore_test::free_world(20, 10);
  explore_test::set_cell(world, 0, 9, explore::CellState::Occupied);
  explore::LaserConfig laser;
  laser.rays = 360;
  laser.range = 30;
  laser.fov_deg = 360;
  return explore::build_instance(std::make_shared<const explore::World>(world), nodes, laser, "frontier room");
}

int pick(explore::Policy& policy, const explore::ProblemInstance& inst, const EvidenceGrid& belief) {
  explore::EpisodeConfig config;
  config.budget = 1000;
  explore::Episode ep(inst, config, belief, 0);
  explore::Rng rng(1);
  const std::vector<int> feasible = ep.feasible_actions();
  const int chosen = policy.select(ep, feasible, rng);
  const auto& scores = policy.last_scores();
  EXPECT_EQ(scores.size(), feasible.size());
  // The chosen node scores highest, ties to the lowest index (what the online planner reports).
  const auto best = std::max_element(scores.begin(), scores.end());
  EXPECT_EQ(feasible[static_cast<std::size_t>(best - scores.begin())], chosen);
  return chosen;
}

TEST(Frontier, EachPolicyPicksTheCandidateNearestItsFrontier) {
  const EvidenceGrid b = belief_of(kRoom);
  // 0: the robot; 1 beyond the door; 2 beside the pocket; 3 by the lone cell; 4 far in the unknown.
  const auto inst = room_instance({at(1.5, 4.5), at(7.2, 5.1), at(2.6, 7.4), at(1.4, 1.6), at(17.5, 8.5)});
  explore::FrontierSettings s;
  // explore_lite's cost at its defaults: 3·d − n (r = 1). Door: 3·5 − 2 = 13; pocket: nearest cell
  // (2, 8) at hypot(1, 4) = 4.12, 3·4.12 − 2 = 10.4; lone cell: 3·3.16 − 1 = 8.5, the cheapest.
  explore::FrontierCostPolicy cost(s);
  EXPECT_EQ(pick(cost, inst, b), 3);
  // A size-loving scale: gain_scale 10 makes every frontier's size count more than its distance; the
  // pocket and the door tie on size, and the pocket is nearer.
  s.gain_scale = 10;
  explore::FrontierCostPolicy sized(s);
  EXPECT_EQ(pick(sized, inst, b), 2);
  s.gain_scale = 1;
  s.min_size = 1.5;  // the lone cell no longer counts: the pocket is the cheapest
  explore::FrontierCostPolicy no_lone(s);
  EXPECT_EQ(pick(no_lone, inst, b), 2);
  s.min_size = 2.5;  // no frontier counts: the nearest feasible node
  explore::FrontierCostPolicy none(s);
  EXPECT_EQ(pick(none, inst, b), 3);
  // Yamauchi: the free cell beside a frontier nearest by a free drive is (1, 2) next to the lone
  // cell (2 m from the robot's cell), so the candidate nearest it.
  explore::FrontierNearestPolicy nearest(explore::FrontierSettings{});
  EXPECT_EQ(pick(nearest, inst, b), 3);
  explore::FrontierSettings big;
  big.min_size = 1.5;  // then the pocket's free side at (2, 7), 2 + √2 m away; the door's is 4 m
  explore::FrontierNearestPolicy nearest_big(big);
  EXPECT_EQ(pick(nearest_big, inst, b), 2);
}

TEST(Frontier, CostGoalCentroidOrClosestCell) {
  // One long frontier: the unknown column x = 6 beside a free room x < 6, robot at the bottom. Its
  // centroid is halfway up; its cell closest to the robot is at the bottom.
  std::vector<std::string> rows(10, "......??????????????");
  const EvidenceGrid b = belief_of(rows);
  const auto inst = room_instance({at(1.5, 0.5), at(6.5, 5.1), at(6.5, 0.6)});
  explore::FrontierSettings s;
  explore::FrontierCostPolicy centroid(s);
  EXPECT_EQ(pick(centroid, inst, b), 1);
  s.goal_closest = true;
  explore::FrontierCostPolicy closest(s);
  EXPECT_EQ(pick(closest, inst, b), 2);
  EXPECT_NE(centroid.about().find("centroid"), std::string::npos);
  EXPECT_NE(closest.about().find("closest"), std::string::npos);
}

TEST(Frontier, ConfigKeysAreReadAndCheckedByName) {
  auto read = [](const std::string& extra) {
    explore::ConfigTree t =
        explore::ConfigTree::from_string("world: {generator: block_world, width: 50, height: 50}\n" + extra, "f.yaml");
    const explore::ExperimentConfig c = explore::read_experiment(t, explore::standard_policies());
    t.check_unknown_keys();
    return c.policy.frontier;
  };
  const explore::FrontierSettings f =
      read("frontier: {potential_scale: 1.5, gain_scale: 2, min_size: 0.3, goal: closest}\n");
  EXPECT_EQ(f.potential_scale, 1.5);
  EXPECT_EQ(f.gain_scale, 2.0);
  EXPECT_EQ(f.min_size, 0.3);
  EXPECT_TRUE(f.goal_closest);
  EXPECT_FALSE(read("").goal_closest) << "explore_lite drives to the centroid";
  explore_test::expect_input_error([&] { read("frontier: {goal: middle}\n"); }, "frontier.goal");
  explore_test::expect_input_error([&] { read("frontier: {potential_scale: -1}\n"); }, "potential_scale");
  explore_test::expect_input_error([&] { read("frontier: {min_size: .inf}\n"); }, "min_size");
}

}  // namespace
