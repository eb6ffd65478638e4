// Seeded synthetic 3D worlds: office_desk, ladder, construction_site (src/explore/world/generator.h);
// office_room has its own tests (tests/office_room_test.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "explore/error.h"
#include "explore/core/rng.h"
#include "explore/experiment/config_tree.h"
#include "explore/experiment/generator_config.h"
#include "explore/world/generator.h"
#include "test_util.h"

namespace explore {
namespace {

using explore_test::kPi;

/// The generator's config, at another resolution with the same metric extent when `resolution` > 0.
GeneratorConfig config_for(const std::string& name, double resolution = 0) {
  GeneratorConfig c(name);
  if (resolution > 0) {
    const double scale = c.resolution / resolution;
    c.width = static_cast<int>(std::lround(c.width * scale));
    c.height = static_cast<int>(std::lround(c.height * scale));
    c.depth = static_cast<int>(std::lround(c.depth * scale));
    c.resolution = resolution;
  }
  return c;
}

World make(const GeneratorConfig& config, std::uint64_t seed) {
  Rng rng(seed);
  return draw_world(config, rng);
}
World make(const std::string& name, std::uint64_t seed) { return make(config_for(name), seed); }

std::size_t count(const World& w, CellState s) {
  return static_cast<std::size_t>(std::count(w.cells.begin(), w.cells.end(), s));
}

struct Bounds {
  int x0 = 1 << 30, x1 = -1, y0 = 1 << 30, y1 = -1, z0 = 1 << 30, z1 = -1;
};
Bounds occupied_bounds(const World& w) {
  Bounds b;
  const auto& g = w.geometry;
  for (std::uint32_t i = 0; i < w.cells.size(); ++i) {
    if (w.cells[i] != CellState::Occupied) continue;
    int x, y, z;
    g.coords(i, x, y, z);
    b.x0 = std::min(b.x0, x), b.x1 = std::max(b.x1, x);
    b.y0 = std::min(b.y0, y), b.y1 = std::max(b.y1, y);
    b.z0 = std::min(b.z0, z), b.z1 = std::max(b.z1, z);
  }
  return b;
}

/// Sizes of the 26-connected components of Occupied voxels, largest first.
std::vector<std::size_t> components(const World& w) {
  return explore_test::component_sizes(w, CellState::Occupied, true);
}

/// Fraction of points on a horizontal circle (around the objects' bounding-box centre, `height` above
/// the lowest object voxel's bottom) that fall in Free voxels.
double free_on_ring(const World& w, double radius, double height) {
  const auto& g = w.geometry;
  const Bounds b = occupied_bounds(w);
  const double cx = g.origin_x + 0.5 * (b.x0 + b.x1 + 1) * g.resolution;
  const double cy = g.origin_y + 0.5 * (b.y0 + b.y1 + 1) * g.resolution;
  const double z = g.origin_z + b.z0 * g.resolution + height;
  int free = 0, total = 720;
  for (int k = 0; k < total; ++k) {
    const double a = 2 * kPi * k / total;
    int x, y, zc;
    if (g.cell_of(cx + radius * std::cos(a), cy + radius * std::sin(a), z, x, y, zc) &&
        w.at(x, y, zc) == CellState::Free)
      ++free;
  }
  return static_cast<double>(free) / total;
}

const std::vector<std::string> kNames = {"office_desk", "ladder", "construction_site"};

TEST(Generators3D, NamesAndDefaultGrids) {
  std::vector<std::string> names;
  for (const auto& k : generator_kinds())
    if (k.dims == 3) names.push_back(k.name);
  std::vector<std::string> expected = kNames;
  expected.push_back("office_room");  // a room rather than a scene on a floor: tests/office_room_test.cpp
  EXPECT_EQ(names, expected);
  EXPECT_FALSE(GeneratorConfig("parallel_lines").volumetric());
  const GeneratorConfig desk("office_desk");
  EXPECT_TRUE(desk.volumetric());
  EXPECT_EQ(desk.width, 120);
  EXPECT_EQ(desk.height, 120);
  EXPECT_EQ(desk.depth, 60);
  EXPECT_DOUBLE_EQ(desk.resolution, 0.04);
  const GeneratorConfig ladder("ladder");
  EXPECT_EQ(ladder.depth, 65);
  EXPECT_DOUBLE_EQ(ladder.resolution, 0.04);
  const GeneratorConfig site("construction_site");
  EXPECT_NEAR(site.width * site.resolution, 12.0, 1e-9);
  EXPECT_NEAR(site.depth * site.resolution, 3.0, 1e-9);
  try {
    GeneratorConfig chair("office_chair");
    FAIL() << "unknown generator accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("office_chair"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("office_desk"), std::string::npos) << e.what();
  }
  GeneratorConfig flat("ladder");
  flat.depth = 2;
  EXPECT_THROW(make(flat, 1), InputError);
  flat = GeneratorConfig("ladder");
  flat.width = 2;
  EXPECT_THROW(make(flat, 1), InputError);
}

TEST(Generators3D, SameSeedSameWorldDifferentSeedsDiffer) {
  for (const auto& name : kNames) {
    const World a = make(name, 7), b = make(name, 7), c = make(name, 8);
    EXPECT_EQ(a.cells, b.cells) << name;
    EXPECT_NE(a.cells, c.cells) << name;
    EXPECT_EQ(a.cells.size(), a.geometry.size()) << name;
  }
}

TEST(Generators3D, FloorIsOutsideAndObjectsStandInsideTheGrid) {
  for (const auto& name : kNames)
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
      const World w = make(name, seed);
      const auto& g = w.geometry;
      const std::size_t layer = static_cast<std::size_t>(g.width) * g.height;
      EXPECT_EQ(count(w, CellState::Outside), layer) << name << " seed " << seed;
      for (std::size_t i = 0; i < layer; ++i) ASSERT_EQ(w.cells[i], CellState::Outside) << name << " floor voxel " << i;
      ASSERT_GT(count(w, CellState::Occupied), 0u) << name << " seed " << seed;
      const Bounds b = occupied_bounds(w);
      EXPECT_EQ(b.z0, 1) << name << " seed " << seed << ": objects stand on the floor";
      // Nothing touches the grid's sides or top: every object fits with a free voxel to spare.
      EXPECT_GT(b.x0, 0) << name << " seed " << seed;
      EXPECT_GT(b.y0, 0) << name << " seed " << seed;
      EXPECT_LT(b.x1, g.width - 1) << name << " seed " << seed;
      EXPECT_LT(b.y1, g.height - 1) << name << " seed " << seed;
      EXPECT_LT(b.z1, g.depth - 1) << name << " seed " << seed;
    }
}

TEST(Generators3D, OfficeDeskTopIsASlabAtTheDrawnHeight) {
  for (double h : {0.70, 0.78})
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      GeneratorConfig p("office_desk");
      p.set("desk_height_min", h), p.set("desk_height_max", h);
      const World w = make(p, seed);
      const auto& g = w.geometry;
      auto layer_near_centre = [&](double z_above_floor) {
        const int cz = static_cast<int>(std::floor(g.to_grid_z(g.origin_z + g.resolution + z_above_floor)));
        int n = 0;
        for (int cy = 0; cy < g.height; ++cy)
          for (int cx = 0; cx < g.width; ++cx) {
            const double dx = g.cell_center_x(cx) - 0.5 * g.extent_x(), dy = g.cell_center_y(cy) - 0.5 * g.extent_y();
            if (dx * dx + dy * dy <= 1.0 && w.at(cx, cy, cz) == CellState::Occupied) ++n;
          }
        return n;
      };
      // The desk top (at least 1.2 m x 0.6 m) fills most of the voxel layer just below its surface.
      const int top = layer_near_centre(h - 0.015);
      EXPECT_GT(top, 0.6 * 1.2 * 0.6 / (g.resolution * g.resolution)) << "height " << h << " seed " << seed;
      // Well above and below it only the objects on it, and legs / panels / the chair.
      EXPECT_LT(layer_near_centre(h + 0.1), 0.5 * top) << "height " << h << " seed " << seed;
      EXPECT_LT(layer_near_centre(h - 0.2), 0.5 * top) << "height " << h << " seed " << seed;
    }
}

TEST(Generators3D, ViewRingAroundTheSceneIsFree) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const World desk = make("office_desk", seed);
    EXPECT_GE(free_on_ring(desk, 1.5, 1.2), 0.9) << "office_desk seed " << seed;
    EXPECT_GE(free_on_ring(desk, 2.0, 1.8), 0.9) << "office_desk seed " << seed;
    const World ladder = make("ladder", seed);
    EXPECT_GE(free_on_ring(ladder, 1.5, 1.2), 0.9) << "ladder seed " << seed;
    EXPECT_GE(free_on_ring(ladder, 2.0, 1.8), 0.9) << "ladder seed " << seed;
    EXPECT_GE(free_on_ring(ladder, 0.8, 0.4), 0.9) << "ladder seed " << seed;
  }
}

TEST(Generators3D, ObjectCountsAndConnectivityAreSensible) {
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    {
      const World w = make("office_desk", seed);
      const std::size_t n = count(w, CellState::Occupied);
      EXPECT_GT(n, 800u) << seed;
      EXPECT_LT(n, 12000u) << seed;
      const auto comps = components(w);
      EXPECT_LE(comps.size(), 8u) << seed;  // desk with everything on it, chair, floor items
      EXPECT_GE(comps[0], 0.4 * n) << seed;
    }
    {
      const World w = make("ladder", seed);
      const std::size_t n = count(w, CellState::Occupied);
      EXPECT_GT(n, 100u) << seed;
      EXPECT_LT(n, 3000u) << seed;
      EXPECT_EQ(components(w).size(), 1u) << seed << ": rails, rungs and braces form one structure";
      const Bounds b = occupied_bounds(w);
      EXPECT_GE((b.z1 + 1) * w.geometry.resolution, 0.9 * GeneratorConfig("ladder").get("height_min")) << seed;
    }
    {
      const World w = make("construction_site", seed);
      const auto& g = w.geometry;
      const std::size_t n = count(w, CellState::Occupied);
      EXPECT_GT(n, 800u) << seed;
      EXPECT_LT(n, 0.03 * w.cells.size()) << seed << ": sparse";
      const auto comps = components(w);
      EXPECT_GE(comps.size(), 3u) << seed << ": several separate objects";
      EXPECT_LE(comps.size(), 3 * GeneratorConfig("construction_site").get("objects_max")) << seed;
      const Bounds b = occupied_bounds(w);
      EXPECT_GE(b.x1 - b.x0, 0.5 * g.width) << seed << ": spread over the area";
      EXPECT_GE(b.y1 - b.y0, 0.5 * g.height) << seed << ": spread over the area";
    }
  }
}

TEST(Generators3D, ThinPartsSurviveCoarseVoxels) {
  // Rails and rungs are a few centimetres thick; at 10 cm voxels the ladder must still be one piece
  // reaching its full height, and every desk scene must still show the monitor above the desk.
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    GeneratorConfig p = config_for("ladder", 0.1);
    p.set("height_min", 2.0), p.set("height_max", 2.0);
    const World ladder = make(p, seed);
    EXPECT_EQ(components(ladder).size(), 1u) << seed;
    EXPECT_GE((occupied_bounds(ladder).z1 + 1) * 0.1, 1.9) << seed;
    GeneratorConfig d = config_for("office_desk", 0.08);
    d.set("desk_height_min", 0.72), d.set("desk_height_max", 0.72);
    d.set("lamp_probability", 0);
    d.set("clutter_min", 0), d.set("clutter_max", 0);
    const World desk = make(d, seed);
    // Only the monitor (its screen is at least 0.28 m tall) rises 0.3 m above the desk top.
    EXPECT_GE((occupied_bounds(desk).z1 + 1) * 0.08, 0.72 + 0.3) << seed;
  }
}

TEST(Generators3D, LadderLeanFollowsTilt) {
  auto lean = [](double tilt_deg, std::uint64_t seed) {
    GeneratorConfig p("ladder");
    p.set("a_frame_probability", 0);
    p.set("extension_probability", 0);
    p.set("tilt_min_deg", tilt_deg), p.set("tilt_max_deg", tilt_deg);
    p.set("height_min", 2.0), p.set("height_max", 2.0);
    const World w = make(p, seed);
    const auto& g = w.geometry;
    auto centroid = [&](int cz, double& x, double& y) {
      x = y = 0;
      int n = 0;
      for (int cy = 0; cy < g.height; ++cy)
        for (int cx = 0; cx < g.width; ++cx)
          if (w.at(cx, cy, cz) == CellState::Occupied) x += cx, y += cy, ++n;
      x /= n, y /= n;
    };
    double x0, y0, x1, y1;
    centroid(2, x0, y0);
    centroid(occupied_bounds(w).z1 - 3, x1, y1);
    return std::hypot(x1 - x0, y1 - y0) * g.resolution;
  };
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    EXPECT_LT(lean(0, seed), 0.2) << seed;
    EXPECT_GT(lean(20, seed), 0.5) << seed;  // 2 m · tan 20° ≈ 0.73 m
  }
}

TEST(Generators3D, SurfaceOnlyKeepsExactlyTheVisibleShell) {
  GeneratorConfig solid_params("construction_site");
  solid_params.surface_only = false;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const World surface = make("construction_site", seed);
    const World solid = make(solid_params, seed);
    const auto& g = surface.geometry;
    EXPECT_LT(count(surface, CellState::Occupied), count(solid, CellState::Occupied)) << seed;
    for (int z = 1; z < g.depth; ++z)
      for (int y = 0; y < g.height; ++y)
        for (int x = 0; x < g.width; ++x) {
          if (solid.at(x, y, z) != CellState::Occupied) {
            ASSERT_NE(surface.at(x, y, z), CellState::Occupied);
            continue;
          }
          bool exposed = false;
          for (auto [dx, dy, dz] :
               std::vector<std::array<int, 3>>{{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}})
            exposed =
                exposed || (g.contains(x + dx, y + dy, z + dz) && solid.at(x + dx, y + dy, z + dz) == CellState::Free);
          ASSERT_EQ(surface.at(x, y, z) == CellState::Occupied, exposed) << x << "," << y << "," << z;
        }
  }
}

TEST(Generators3D, GridTooSmallIsAnInputError) {
  GeneratorConfig desk("office_desk");
  desk.width = desk.height = 25;  // 1 m: the desk alone is wider
  try {
    make(desk, 3);
    FAIL() << "a 1 m grid accepted an office desk";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("world.width"), std::string::npos) << e.what();
  }
  GeneratorConfig site("construction_site");
  site.depth = 12;  // 1.2 m: walls are up to 2.2 m
  site.set("wall_probability", 1);
  site.set("wall_height_min", 2.0);
  try {
    make(site, 3);
    FAIL() << "a 1.2 m tall grid accepted a 2 m wall";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("world.depth"), std::string::npos) << e.what();
  }
}

TEST(Generators3D, ValidateNamesTheBadField) {
  for (const auto& name : kNames) EXPECT_NO_THROW(validate(GeneratorConfig(name), "world.")) << name;
  struct Case {
    std::string generator, key;
    double value;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"office_desk", "clutter_min", 11, "world.office_desk.clutter_min: must be <= clutter_max"},
      {"office_desk", "clutter_min", -1, "world.office_desk.clutter_min: must be >= 0"},
      {"office_desk", "desk_width_max", -1, "world.office_desk.desk_width_max: must be positive"},
      {"office_desk", "desk_height_min", 0.9, "world.office_desk.desk_height_min: must be <= desk_height_max"},
      {"office_desk", "lamp_probability", 1.5, "world.office_desk.lamp_probability: must be in [0, 1]"},
      {"office_desk", "floor_clutter_max", 11, "world.office_desk.floor_clutter_max: must be <= 10"},
      {"office_desk", "offset_max", -0.1, "world.office_desk.offset_max: must be >= 0"},
      {"ladder", "rungs_min", 0, "world.ladder.rungs_min: must be >= 1"},
      {"ladder", "height_min", 3, "world.ladder.height_min: must be <= height_max"},
      {"ladder", "tilt_max_deg", 80, "world.ladder.tilt_max_deg: must be <= 45"},
      {"ladder", "spread_min_deg", 20, "world.ladder.spread_min_deg: must be <= spread_max_deg"},
      {"ladder", "rail_depth_min", 0, "world.ladder.rail_depth_min: must be positive"},
      {"construction_site", "objects_min", 0, "world.construction_site.objects_min: must be >= 1"},
      {"construction_site", "wall_height_min", 3,
       "world.construction_site.wall_height_min: must be <= wall_height_max"},
      {"construction_site", "spacing", -1, "world.construction_site.spacing: must be >= 0"},
      {"construction_site", "pallet_stack_max", 0, "world.construction_site.pallet_stack_max: must be in [1, 10]"},
  };
  for (const auto& c : cases) {
    GeneratorConfig p(c.generator);
    p.set(c.key, c.value);
    try {
      validate(p, "world.");
      ADD_FAILURE() << "accepted: " << c.message;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), c.message);
    }
  }
}

TEST(Generators3D, ReadsConfigAndPrefixesErrorsWithOrigin) {
  ConfigTree t = ConfigTree::from_string(
      "world:\n"
      "  generator: office_desk\n"
      "  surface_only: false\n"
      "  office_desk: {clutter_min: 5, clutter_max: 6, desk_height_min: 0.72}\n",
      "test.yaml");
  GeneratorConfig p;
  read_generator(t, p);
  EXPECT_EQ(p.name(), "office_desk");
  EXPECT_EQ(p.depth, 60);
  EXPECT_FALSE(p.surface_only);
  EXPECT_EQ(p.get("clutter_min"), 5);
  EXPECT_EQ(p.get("clutter_max"), 6);
  EXPECT_DOUBLE_EQ(p.get("desk_height_min"), 0.72);
  EXPECT_DOUBLE_EQ(p.get("desk_height_max"), GeneratorConfig("office_desk").get("desk_height_max"));
  EXPECT_NO_THROW(t.check_unknown_keys());
  EXPECT_TRUE(t.resolved().dump().find("floor_clutter_max") != std::string::npos) << "defaults are recorded";

  ConfigTree bad =
      ConfigTree::from_string("world:\n  generator: office_desk\n  office_desk:\n    clutter_min: 12\n", "bad.yaml");
  GeneratorConfig q;
  try {
    read_generator(bad, q);
    FAIL() << "clutter_min > clutter_max accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "bad.yaml: world.office_desk.clutter_min: must be <= clutter_max");
  }
  // Another generator's parameters are not read, so the tree reports them as unknown keys.
  ConfigTree other =
      ConfigTree::from_string("world:\n  generator: ladder\n  office_desk:\n    clutter_min: 2\n", "other.yaml");
  GeneratorConfig r;
  read_generator(other, r);
  EXPECT_THROW(other.check_unknown_keys(), InputError);
}

}  // namespace
}  // namespace explore
