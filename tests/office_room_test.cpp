// The office_room generator (world/generators/office_room.cpp) and views sampled anywhere in the free
// space (views.placement: free_space, explore/views.h): a room of furniture with Outside beyond its
// walls, aisles where a robot's views stand, and the config keys of each placement.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "explore/error.h"
#include "explore/core/rng.h"
#include "explore/experiment/config_tree.h"
#include "explore/experiment/experiment.h"
#include "explore/experiment/generator_config.h"
#include "explore/world/generator.h"
#include "explore/views.h"
#include "explore/experiment/standard_policies.h"
#include "test_util.h"

namespace explore {
namespace {

World room(std::uint64_t seed, const GeneratorConfig& config = GeneratorConfig("office_room")) {
  Rng rng(seed);
  return draw_world(config, rng);
}

struct Box {
  int x0 = 1 << 30, x1 = -1, y0 = 1 << 30, y1 = -1, z1 = -1;
};

/// The box of the cells in `state` above the floor layer.
Box bounds_of(const World& w, CellState state) {
  Box b;
  const auto& g = w.geometry;
  for (int z = 1; z < g.depth; ++z)
    for (int y = 0; y < g.height; ++y)
      for (int x = 0; x < g.width; ++x)
        if (w.at(x, y, z) == state)
          b.x0 = std::min(b.x0, x), b.x1 = std::max(b.x1, x), b.y0 = std::min(b.y0, y), b.y1 = std::max(b.y1, y),
          b.z1 = std::max(b.z1, z);
  return b;
}

TEST(OfficeRoom, IsARoomOfFurnitureWithOutsideBeyondItsWalls) {
  const GeneratorConfig config("office_room");
  EXPECT_EQ(config.width, 180);
  EXPECT_EQ(config.depth, 50);
  EXPECT_DOUBLE_EQ(config.resolution, 0.05);
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const World w = room(seed);
    EXPECT_EQ(w.cells, room(seed).cells) << "the same seed, the same room";
    EXPECT_NE(w.cells, room(seed + 10).cells);
    const auto& g = w.geometry;
    // Inside the walls every column above the floor is Free or Occupied; beyond them all Outside.
    const Box inside = bounds_of(w, CellState::Free);
    const double room_w = (inside.x1 - inside.x0 + 1) * g.resolution,
                 room_d = (inside.y1 - inside.y0 + 1) * g.resolution;
    EXPECT_GE(room_w, config.get("room_width_min") - 2 * g.resolution) << seed;
    EXPECT_LE(room_w, config.get("room_width_max") + g.resolution) << seed;
    EXPECT_GE(room_d, config.get("room_depth_min") - 2 * g.resolution) << seed;
    EXPECT_LE(room_d, config.get("room_depth_max") + g.resolution) << seed;
    for (int z = 1; z < g.depth; ++z)
      for (int y = 0; y < g.height; ++y)
        for (int x = 0; x < g.width; ++x) {
          const bool in = x >= inside.x0 && x <= inside.x1 && y >= inside.y0 && y <= inside.y1;
          ASSERT_EQ(w.at(x, y, z) == CellState::Outside, !in)
              << "seed " << seed << " voxel " << x << " " << y << " " << z;
        }
    for (int i = 0; i < g.width * g.height; ++i) ASSERT_EQ(w.cells[i], CellState::Outside) << "the floor layer";
    // Several pieces of furniture, none taller than the tallest shelf allowed.
    const auto pieces = explore_test::component_sizes(w, CellState::Occupied, true);
    EXPECT_GE(pieces.size(), 3u) << seed;
    EXPECT_LE((bounds_of(w, CellState::Occupied).z1) * g.resolution, config.get("shelf_height_max") + 2 * g.resolution);
  }
}

TEST(OfficeRoom, FreeSpaceViewsStandInTheAislesWithTheirClearance) {
  const World w = room(3);
  ViewSamplingConfig views;
  views.placement = ViewPlacement::FreeSpace;
  views.height_min = 0.5, views.height_max = 1.6, views.clearance = 0.25;
  views.pitch_min_deg = -10, views.pitch_max_deg = 35;
  const auto nodes = sample_nodes(w, 100, 9, std::nullopt, views);
  ASSERT_EQ(nodes.size(), 100u);
  EXPECT_EQ(nodes.size(), sample_nodes(w, 100, 9, std::nullopt, views).size());
  const auto& g = w.geometry;
  const int reach = static_cast<int>(std::ceil(views.clearance / g.resolution - 1e-9));
  double heading_spread = 0;
  for (const Pose& p : nodes) {
    int vx, vy, vz;
    ASSERT_TRUE(g.cell_of(p.x, p.y, p.z, vx, vy, vz));
    for (int z = vz - reach; z <= vz + reach; ++z)
      for (int y = vy - reach; y <= vy + reach; ++y)
        for (int x = vx - reach; x <= vx + reach; ++x) ASSERT_EQ(w.at(x, y, z), CellState::Free) << "clearance";
    EXPECT_GE(p.pitch, -10 * kPi / 180 - 1e-12);
    EXPECT_LE(p.pitch, 35 * kPi / 180 + 1e-12);
    heading_spread = std::max(heading_spread, std::fabs(p.heading));
  }
  EXPECT_GT(heading_spread, 2.5) << "free-space views look every way, not at the centre";
  views.clearance = 2.0;  // no spot 2 m from every wall and piece of furniture: an error, not a hang
  explore_test::expect_input_error([&] { sample_nodes(w, 100, 9, std::nullopt, views); }, "views.clearance");
}

TEST(OfficeRoom, BadParametersNameTheirField) {
  GeneratorConfig c("office_room");
  c.set("room_width_max", 20);
  explore_test::expect_input_error([&] { validate(c, "world."); }, "world.width/height");
  c = GeneratorConfig("office_room");
  c.set("desks_min", 5);
  explore_test::expect_input_error([&] { validate(c, "world."); }, "world.office_room.desks_min: must be <= desks_max");
  c = GeneratorConfig("office_room");
  c.depth = 30;  // 1.5 m: shelves are up to 2 m
  explore_test::expect_input_error([&] { validate(c, "world."); }, "world.depth");
  c = GeneratorConfig("office_room");
  c.set("aisle", -1);
  explore_test::expect_input_error([&] { validate(c, "world."); }, "world.office_room.aisle: must be >= 0");
}

ExperimentConfig read(const std::string& yaml) {
  ConfigTree t = ConfigTree::from_string(yaml, "views.yaml");
  ExperimentConfig c = read_experiment(t, explore::standard_policies());
  t.check_unknown_keys();
  return c;
}

TEST(ViewPlacement, EachPlacementReadsItsKeysAndRefusesTheOthers) {
  const std::string base = "world:\n  generator: office_room\nsensor:\n  type: depth_camera\n";
  const ExperimentConfig ring = read(base);
  EXPECT_EQ(ring.views.placement, ViewPlacement::Ring) << "the paper's ring stays the default";
  const ExperimentConfig free =
      read(base + "views:\n  placement: free_space\n  clearance: 0.4\n  pitch_min_deg: 0\n  pitch_max_deg: 20\n");
  EXPECT_EQ(free.views.placement, ViewPlacement::FreeSpace);
  EXPECT_DOUBLE_EQ(free.views.clearance, 0.4);
  EXPECT_DOUBLE_EQ(free.views.pitch_max_deg, 20);
  explore_test::expect_input_error([&] { read(base + "views:\n  placement: inside\n"); }, "must be ring or free_space");
  explore_test::expect_input_error([&] { read(base + "views:\n  placement: free_space\n  radius_min: 1\n"); },
                                   "views.radius_min");
  explore_test::expect_input_error([&] { read(base + "views:\n  clearance: 0.3\n"); },
                                   "does not apply to views.placement: ring");
  explore_test::expect_input_error(
      [&] { read(base + "views:\n  placement: free_space\n  pitch_min_deg: 40\n  pitch_max_deg: 20\n"); },
      "pitch_min_deg");
}

}  // namespace
}  // namespace explore
