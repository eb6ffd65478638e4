// Seeded world generators (all four) and node sets: determinism for a seed, different seeds give
// different results, every world has objects and free space, nodes lie on free cells, and the start
// option is honoured and validated.
#include <gtest/gtest.h>

#include <array>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "explore/error.h"
#include "explore/world/generator.h"
#include "explore/views.h"
#include "test_util.h"

namespace {

/// The 2D generators (the 3D ones are tested in generators3d_test.cpp).
const std::vector<std::string> kGenerators2d = {"parallel_lines", "periphery_blocks", "poisson_disks", "block_world"};

using explore::CellState;
using explore::GeneratorConfig;
using explore::InputError;
using explore::Pose;
using explore::World;
using explore_test::kPi;

GeneratorConfig small(const std::string& name) {
  GeneratorConfig c(name);
  c.width = 120;
  c.height = 90;
  c.resolution = 1.0;
  return c;
}

bool same_nodes(const std::vector<Pose>& a, const std::vector<Pose>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].x != b[i].x || a[i].y != b[i].y || a[i].heading != b[i].heading) return false;
  return true;
}

TEST(Generators, TheRegistryListsEveryGeneratorWithItsDimensionAndGrid) {
  const std::vector<std::string> expected = {"parallel_lines", "periphery_blocks",  "poisson_disks",
                                             "block_world",    "floor_plan",        "office_desk",
                                             "ladder",         "construction_site", "office_room"};
  EXPECT_EQ(explore::generator_names(), expected);
  for (const auto& kind : explore::generator_kinds()) {
    const GeneratorConfig c(kind.name);
    EXPECT_EQ(c.name(), kind.name);
    EXPECT_EQ(c.volumetric(), kind.dims == 3) << kind.name;
    EXPECT_EQ(c.width, kind.grid.width) << kind.name;
    EXPECT_EQ(c.depth, kind.dims == 3 ? kind.grid.depth : 1) << kind.name;
    EXPECT_FALSE(c.keys().empty()) << kind.name;
    EXPECT_FALSE(kind.description.empty()) << kind.name;
  }
  EXPECT_EQ(GeneratorConfig{}.name(), "parallel_lines");
}

TEST(Generators, ParametersAreSetAndReadByKeyAndCopiesAreDeep) {
  GeneratorConfig a("block_world");
  EXPECT_EQ(a.get("count_min"), 10);
  a.set("count_min", 3);
  a.set("rotated_fraction", 0.25);
  GeneratorConfig b = a;
  b.set("count_min", 7);
  EXPECT_EQ(a.get("count_min"), 3);  // the copy owns its parameters
  EXPECT_EQ(b.get("count_min"), 7);
  EXPECT_EQ(b.get("rotated_fraction"), 0.25);
  b = GeneratorConfig("ladder");
  EXPECT_EQ(b.get("rungs_max"), 10);
  auto message = [](auto&& f) {
    try {
      f();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message([&] { a.set("count_min", 2.5); }), "world.block_world.count_min: must be a whole number");
  EXPECT_EQ(message([&] { a.set("gap_min_frac", 0.1); }),
            "world.block_world.gap_min_frac: unknown parameter of block_world");
  EXPECT_EQ(message([&] { a.get("radius"); }), "world.block_world.radius: unknown parameter of block_world");
  a.set("count_max", 2);
  EXPECT_EQ(message([&] { explore::validate(a, "world."); }), "world.block_world.count_min: must be <= count_max");
}

TEST(Generators, SameSeedSameWorldDifferentSeedDifferentWorld) {
  for (const auto& name : kGenerators2d) {
    const GeneratorConfig c = small(name);
    const World a = explore::generate_world(c, 17);
    const World b = explore::generate_world(c, 17);
    const World other = explore::generate_world(c, 18);
    EXPECT_EQ(a.geometry.width, 120) << name;
    EXPECT_EQ(a.geometry.height, 90) << name;
    ASSERT_EQ(a.cells.size(), a.geometry.size()) << name;
    EXPECT_EQ(a.cells, b.cells) << name << ": same seed must give the same world";
    EXPECT_NE(a.cells, other.cells) << name << ": seeds 17 and 18 gave identical worlds";
  }
}

TEST(Generators, EveryWorldHasObjectAndFreeCells) {
  for (const auto& name : kGenerators2d)
    for (std::uint64_t seed = 0; seed < 12; ++seed) {
      const World w = explore::generate_world(small(name), seed);
      EXPECT_GT(w.count(CellState::Occupied), 0u) << name << " seed " << seed;
      EXPECT_GT(w.count(CellState::Free), 0u) << name << " seed " << seed;
      EXPECT_EQ(w.count(CellState::Outside), 0u) << name << " seed " << seed;
      EXPECT_NO_THROW(w.validate()) << name << " seed " << seed;
    }
  // A sparse Poisson process often draws zero disks; the generator must redraw, never return an empty world.
  GeneratorConfig sparse = small("poisson_disks");
  sparse.set("density", 0.5);  // mean 0.54 disks in 120 m x 90 m: P(0 disks) ≈ 0.58
  for (std::uint64_t seed = 0; seed < 20; ++seed)
    EXPECT_GT(explore::generate_world(sparse, seed).count(CellState::Occupied), 0u) << "seed " << seed;
}

TEST(Generators, InvalidConfigurationsThrowInputError) {
  try {
    GeneratorConfig spiral("spiral");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("world.generator: unknown generator 'spiral' (known: parallel_lines, ", 0),
              0u)
        << e.what();
  }
  GeneratorConfig c = small("block_world");
  c.width = 0;
  EXPECT_THROW(explore::generate_world(c, 1), InputError);
  c = small("parallel_lines");
  c.resolution = -1;
  EXPECT_THROW(explore::generate_world(c, 1), InputError);
  c = small("poisson_disks");
  c.depth = 3;
  EXPECT_THROW(explore::validate(c, "world."), InputError);  // depth applies to 3D generators only
}

TEST(NodeSet, DeterministicForSeedAndDifferentAcrossSeeds) {
  const World w = explore::generate_world(small("block_world"), 5);
  const auto a = explore::sample_nodes(w, 200, 9);
  const auto b = explore::sample_nodes(w, 200, 9);
  const auto c = explore::sample_nodes(w, 200, 10);
  ASSERT_EQ(a.size(), 200u);
  EXPECT_TRUE(same_nodes(a, b));
  EXPECT_FALSE(same_nodes(a, c));
  // With a start, the remaining nodes are still a deterministic function of the seed.
  std::uint32_t free_cell = 0;
  while (w.cells[free_cell] != CellState::Free) ++free_cell;
  const Pose start{w.geometry.cell_center_x(static_cast<int>(free_cell % w.geometry.width)),
                   w.geometry.cell_center_y(static_cast<int>(free_cell / w.geometry.width)), 0.0};
  const auto s1 = explore::sample_nodes(w, 50, 3, start), s2 = explore::sample_nodes(w, 50, 3, start);
  EXPECT_TRUE(same_nodes(s1, s2));
  EXPECT_FALSE(same_nodes(s1, explore::sample_nodes(w, 50, 4, start)));
}

TEST(NodeSet, NodesLieOnFreeCellsWithHeadingsInRange) {
  for (const auto& name : kGenerators2d) {
    const World w = explore::generate_world(small(name), 23);
    const auto nodes = explore::sample_nodes(w, 500, 4);
    ASSERT_EQ(nodes.size(), 500u);
    for (const auto& n : nodes) {
      int cx, cy;
      ASSERT_TRUE(w.geometry.cell_of(n.x, n.y, cx, cy)) << name << ": node outside the map";
      EXPECT_EQ(w.at(cx, cy), CellState::Free) << name << ": node at (" << n.x << ", " << n.y << ")";
      EXPECT_GE(n.heading, -kPi);
      EXPECT_LT(n.heading, kPi);
    }
  }
}

TEST(NodeSet, StartIsHonouredAndValidated) {
  World w = explore_test::free_world(20, 10, 0.5);  // 10 m x 5 m
  w.geometry.origin_x = -2.0;
  w.geometry.origin_y = 1.0;
  explore_test::set_cell(w, 4, 4, CellState::Occupied);  // covers x ∈ [0, 0.5), y ∈ [3, 3.5)
  explore_test::set_cell(w, 10, 2, CellState::Outside);  // covers x ∈ [3, 3.5), y ∈ [2, 2.5)
  const Pose start{1.3, 2.2, 0.25};
  const auto nodes = explore::sample_nodes(w, 30, 7, start);
  ASSERT_EQ(nodes.size(), 30u);
  EXPECT_EQ(nodes[0].x, 1.3);
  EXPECT_EQ(nodes[0].y, 2.2);
  EXPECT_EQ(nodes[0].heading, 0.25);
  // count counts the start: one node only is just the start.
  EXPECT_EQ(explore::sample_nodes(w, 1, 7, start).size(), 1u);

  auto expect_start_error = [&](const Pose& p, const char* what) {
    try {
      explore::sample_nodes(w, 10, 7, p);
      FAIL() << what << ": expected InputError";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("start"), std::string::npos) << what << ": " << e.what();
    }
  };
  expect_start_error(Pose{0.2, 3.2, 0.0}, "inside an obstacle");
  expect_start_error(Pose{3.2, 2.2, 0.0}, "in an outside cell");
  expect_start_error(Pose{-2.1, 2.0, 0.0}, "left of the map");
  expect_start_error(Pose{0.0, 6.0, 0.0}, "above the map (y = 6 is the top edge)");
  expect_start_error(Pose{8.0, 2.0, 0.0}, "right of the map");
  EXPECT_THROW(explore::sample_nodes(w, 0, 7), InputError);
}

TEST(FloorPlan, ABuildingWithConnectedFreeSpaceAndOutsideAroundIt) {
  for (std::uint64_t seed = 0; seed < 6; ++seed) {
    const World w = explore::generate_world(GeneratorConfig("floor_plan"), seed);
    const auto& g = w.geometry;
    ASSERT_EQ(g.width, 900);
    EXPECT_DOUBLE_EQ(g.resolution, 0.05);
    for (int x = 0; x < g.width; ++x) {  // the margin: at least 1 m of Outside along the border
      EXPECT_EQ(w.at(x, 0), CellState::Outside) << seed;
      EXPECT_EQ(w.at(x, g.height - 1), CellState::Outside) << seed;
    }
    const std::size_t free = w.count(CellState::Free), occupied = w.count(CellState::Occupied);
    EXPECT_GT(free, w.cells.size() / 4) << seed;
    EXPECT_GT(occupied, w.cells.size() / 50) << seed << ": walls and furniture";
    EXPECT_GT(w.count(CellState::Outside), 0u) << seed;
    // Doors and cross corridors join every room and corridor; only small pockets between furniture
    // pieces standing in a corner may be closed off.
    const auto parts = explore_test::component_sizes(w, CellState::Free, false);  // 4-connected
    EXPECT_GE(static_cast<double>(parts[0]), 0.99 * static_cast<double>(free))
        << seed << ": " << parts.size() << " parts";
  }
}

TEST(FloorPlan, LooksTheSameAtAnyResolution) {
  // Lengths are metres and the random draws do not depend on the cell size: the same building at 5 and
  // 10 cm cells has the same shares of free, object and outside area.
  for (std::uint64_t seed = 0; seed < 3; ++seed) {
    GeneratorConfig fine("floor_plan"), coarse("floor_plan");
    coarse.width = coarse.height = 450;
    coarse.resolution = 0.1;
    const World a = explore::generate_world(fine, seed), b = explore::generate_world(coarse, seed);
    for (CellState s : {CellState::Free, CellState::Occupied, CellState::Outside}) {
      const double fa = static_cast<double>(a.count(s)) / a.cells.size(),
                   fb = static_cast<double>(b.count(s)) / b.cells.size();
      EXPECT_NEAR(fa, fb, 0.03) << seed << " state " << static_cast<int>(s);
    }
  }
}

/// How the cells of `after` differ from `before`: counts[from][to] over the cells.
std::array<std::array<std::size_t, 3>, 3> changes(const World& before, const World& after) {
  std::array<std::array<std::size_t, 3>, 3> n{};
  for (std::size_t c = 0; c < before.cells.size(); ++c)
    ++n[static_cast<int>(before.cells[c])][static_cast<int>(after.cells[c])];
  return n;
}

TEST(FloorPlan, EachSlamArtefactChangesOnlyWhatItDescribes) {
  // The artefacts are drawn after the plan from the same random stream, so the plain plan of the same
  // seed is what they start from: every changed cell must be one the artefact's rule allows.
  constexpr int F = 0, O = 1, X = 2;  // Free, Occupied, Outside
  for (std::uint64_t seed = 0; seed < 3; ++seed) {
    const World plain = explore::generate_world(GeneratorConfig("floor_plan"), seed);
    auto with = [&](const char* key, double value) {
      GeneratorConfig c("floor_plan");
      c.set(key, value);
      return explore::generate_world(c, seed);
    };
    {  // walls mapped only in part: wall cells become unknown, nothing else changes
      const auto n = changes(plain, with("wall_gap_probability", 0.5));
      EXPECT_GT(n[O][X], 0u) << seed;
      EXPECT_EQ(n[O][F] + n[F][O] + n[F][X] + n[X][F] + n[X][O], 0u) << seed;
    }
    {  // rough walls: free cells beside a wall become occupied
      const World rough = with("wall_roughness_probability", 0.2);
      const auto n = changes(plain, rough);
      EXPECT_GT(n[F][O], 0u) << seed;
      EXPECT_EQ(n[O][F] + n[O][X] + n[F][X] + n[X][F] + n[X][O], 0u) << seed;
      const auto& g = plain.geometry;
      for (int cy = 1; cy + 1 < g.height; ++cy)
        for (int cx = 1; cx + 1 < g.width; ++cx)
          if (plain.at(cx, cy) == CellState::Free && rough.at(cx, cy) == CellState::Occupied) {
            const bool by_wall =
                plain.at(cx - 1, cy) == CellState::Occupied || plain.at(cx + 1, cy) == CellState::Occupied ||
                plain.at(cx, cy - 1) == CellState::Occupied || plain.at(cx, cy + 1) == CellState::Occupied;
            ASSERT_TRUE(by_wall) << seed << ": a rough cell at " << cx << ", " << cy << " touches no wall";
          }
    }
    {  // streaks through doors into unexplored rooms: unknown cells mapped free, still one free region
      const World streaked = with("door_streaks_max", 4);
      const auto n = changes(plain, streaked);
      EXPECT_GT(n[X][F], 0u) << seed;
      EXPECT_EQ(n[O][F] + n[O][X] + n[F][O] + n[F][X] + n[X][O], 0u) << seed;
      const auto parts = explore_test::component_sizes(streaked, CellState::Free, false);
      EXPECT_GE(static_cast<double>(parts[0]), 0.99 * static_cast<double>(streaked.count(CellState::Free))) << seed;
    }
    {  // windows: exterior wall mapped free, and streaks into the unknown beyond
      const auto n = changes(plain, with("window_probability", 0.5));
      EXPECT_GT(n[O][F], 0u) << seed;
      EXPECT_GT(n[X][F], 0u) << seed;
      EXPECT_EQ(n[O][X] + n[F][O] + n[F][X] + n[X][O], 0u) << seed;
    }
  }
}

TEST(FloorPlan, SlamArtefactSettingsOutOfRangeAreRefusedByName) {
  auto refused = [](const char* key, double value, const char* field) {
    GeneratorConfig c("floor_plan");
    c.set(key, value);
    try {
      explore::validate(c, "world.");
      ADD_FAILURE() << key << " = " << value << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(std::string("world.floor_plan.") + field, 0), 0u) << e.what();
    }
  };
  refused("wall_gap_probability", 1.5, "wall_gap_probability");
  refused("wall_gap_length_min", 3.0, "wall_gap_length_min");  // above wall_gap_length_max
  refused("wall_roughness_probability", -0.1, "wall_roughness_probability");
  refused("door_streaks_max", 21, "door_streaks_max");
  refused("window_probability", 2, "window_probability");
  refused("window_streak_length", -1, "window_streak_length");
}

TEST(FloorPlan, AGridTooSmallForABuildingIsRefusedByName) {
  GeneratorConfig c("floor_plan");
  c.width = c.height = 150;  // 7.5 m: no corridor with rooms on both sides fits
  try {
    explore::validate(c, "world.");
    FAIL() << "a 7.5 m grid accepted a floor plan";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("world.floor_plan.building_min_frac: the grid is too small", 0), 0u)
        << e.what();
  }
  c = GeneratorConfig("floor_plan");
  c.set("door_width_max", 3.0);
  EXPECT_THROW(explore::validate(c, "world."), InputError);
}

}  // namespace
