// Map import: ROS map_server YAML + PGM (negate, origin, thresholds, row flip: image row 0 is the top of
// the map), bare P5 and P2 PGMs, save/load round trip, errors, and the real maps in
// ../shared/data/maps2d (Intel, ACES, CSAIL; skipped when the folder is absent).
#include <gtest/gtest.h>

#include <cctype>
#include <string>
#include <vector>

#include "explore/error.h"
#include "explore/world/generator.h"
#include "explore/io/map_import.h"
#include "explore/views.h"
#include "test_util.h"

namespace {

using explore::CellState;
using explore::InputError;
using explore::World;
using explore_test::TempDir;
using explore_test::write_pgm_p2;
using explore_test::write_pgm_p5;
using explore_test::write_text;
constexpr CellState F = CellState::Free, O = CellState::Occupied, X = CellState::Outside;

/// Image rows top to bottom: 4 wide, 3 high.
const std::vector<std::vector<int>> kImage = {
    {0, 254, 254, 205},    // top row    → cy = 2
    {254, 254, 254, 254},  // middle row → cy = 1
    {254, 100, 254, 0},    // bottom row → cy = 0
};

std::string yaml_text(const std::string& image, const std::string& extra) {
  return "image: " + image + "\nresolution: 0.5\norigin: [1.5, -2.0, 0.0]\n" + extra;
}

void expect_cells(const World& w, const std::vector<std::vector<CellState>>& rows_top_down) {
  const int h = static_cast<int>(rows_top_down.size());
  ASSERT_EQ(w.geometry.height, h);
  ASSERT_EQ(w.geometry.width, static_cast<int>(rows_top_down[0].size()));
  for (int row = 0; row < h; ++row)
    for (int cx = 0; cx < w.geometry.width; ++cx)
      EXPECT_EQ(w.at(cx, h - 1 - row), rows_top_down[row][cx]) << "image row " << row << " column " << cx;
}

TEST(MapImport, MapServerYamlWithRowFlipAndOrigin) {
  TempDir dir("map_yaml");
  write_pgm_p5(dir.file("m.pgm"), kImage);
  write_text(dir.file("m.yaml"), yaml_text("m.pgm", "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n"));
  const World w = explore::load_map_yaml(dir.file("m.yaml"));
  EXPECT_EQ(w.geometry.width, 4);
  EXPECT_EQ(w.geometry.height, 3);
  EXPECT_DOUBLE_EQ(w.geometry.resolution, 0.5);
  EXPECT_DOUBLE_EQ(w.geometry.origin_x, 1.5);
  EXPECT_DOUBLE_EQ(w.geometry.origin_y, -2.0);
  // p = (255 − v)/255: 0 → 1 (occupied), 254 → 0.004 (free), 205 → 0.196078 (> 0.196: unknown → Outside),
  // 100 → 0.608 (unknown → Outside).
  expect_cells(w, {{O, F, F, X}, {F, F, F, F}, {F, X, F, O}});
  // Metric check of the flip: the map spans y ∈ [−2, −0.5); the top-left pixel covers x ∈ [1.5, 2),
  // y ∈ [−1, −0.5) (the top of the map).
  int cx, cy;
  ASSERT_TRUE(w.geometry.cell_of(1.75, -0.75, cx, cy));
  EXPECT_EQ(w.at(cx, cy), O);
  ASSERT_TRUE(w.geometry.cell_of(3.25, -1.75, cx, cy));  // bottom-right pixel: y ∈ [−2, −1.5)
  EXPECT_EQ(w.at(cx, cy), O);
  ASSERT_TRUE(w.geometry.cell_of(2.25, -1.75, cx, cy));  // bottom row, column 1: value 100
  EXPECT_EQ(w.at(cx, cy), X);
  // load_map dispatches on the extension and ignores the resolution argument for YAML.
  const World same = explore::load_map(dir.file("m.yaml"), 0.0);
  EXPECT_EQ(same.cells, w.cells);
}

TEST(MapImport, NegateAndCustomThresholds) {
  TempDir dir("map_negate");
  write_pgm_p5(dir.file("m.pgm"), kImage);
  // negate: p = v/255: 0 → 0 (free), 254 → 0.996 (occupied), 205 → 0.804 (occupied), 100 → 0.392 (Outside).
  write_text(dir.file("neg.yaml"), yaml_text("m.pgm", "negate: 1\noccupied_thresh: 0.65\nfree_thresh: 0.196\n"));
  expect_cells(explore::load_map_yaml(dir.file("neg.yaml")), {{F, O, O, O}, {O, O, O, O}, {O, X, O, F}});
  // occupied_thresh 0.5, free_thresh 0.1: 100 → 0.608 (occupied), 205 → 0.196 (Outside), 254 → free.
  write_text(dir.file("thr.yaml"), yaml_text("m.pgm", "negate: 0\noccupied_thresh: 0.5\nfree_thresh: 0.1\n"));
  expect_cells(explore::load_map_yaml(dir.file("thr.yaml")), {{O, F, F, X}, {F, F, F, F}, {F, O, F, O}});
  // free_thresh 0.2: 205 (p = 0.196) is now free.
  write_text(dir.file("thr2.yaml"), yaml_text("m.pgm", "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.2\n"));
  expect_cells(explore::load_map_yaml(dir.file("thr2.yaml")), {{O, F, F, F}, {F, F, F, F}, {F, X, F, O}});
}

TEST(MapImport, BarePgmP5AndP2) {
  TempDir dir("map_pgm");
  write_pgm_p5(dir.file("m.pgm"), kImage);
  const World p5 = explore::load_pgm_map(dir.file("m.pgm"), 0.25);
  EXPECT_DOUBLE_EQ(p5.geometry.resolution, 0.25);
  EXPECT_DOUBLE_EQ(p5.geometry.origin_x, 0.0);
  EXPECT_DOUBLE_EQ(p5.geometry.origin_y, 0.0);
  expect_cells(p5, {{O, F, F, X}, {F, F, F, F}, {F, X, F, O}});
  // ASCII P2 with comments and maxval 1000: p = (1000 − v)/1000.
  write_text(dir.file("a.pgm"), "P2\n# a comment\n3 2\n# another comment\n1000\n0 1000 1000\n500 1000 0\n");
  const World p2 = explore::load_map(dir.file("a.pgm"), 0.1);
  EXPECT_DOUBLE_EQ(p2.geometry.resolution, 0.1);
  expect_cells(p2, {{O, F, F}, {X, F, O}});
  // Same image as P2 and P5 gives the same world.
  write_pgm_p2(dir.file("m2.pgm"), kImage);
  EXPECT_EQ(explore::load_pgm_map(dir.file("m2.pgm"), 0.25).cells, p5.cells);
  // 16-bit P5 (big-endian samples): 0 occupied, 65535 free, 40000 → p = 0.39 Outside.
  write_pgm_p5(dir.file("w.pgm"), {{0, 65535}, {40000, 65535}}, 65535);
  expect_cells(explore::load_pgm_map(dir.file("w.pgm"), 1.0), {{O, F}, {X, F}});
}

TEST(MapImport, SaveAndLoadRoundTrip) {
  TempDir dir("map_roundtrip");
  explore::GeneratorConfig g("block_world");
  g.width = 37;
  g.height = 23;
  g.resolution = 0.5;
  World w = explore::generate_world(g, 4);
  w.cells[w.geometry.index(0, 0)] = CellState::Outside;
  w.cells[w.geometry.index(36, 22)] = CellState::Outside;
  explore::save_map_yaml(w, dir.file("w.yaml"));
  const World back = explore::load_map_yaml(dir.file("w.yaml"));
  EXPECT_EQ(back.geometry.width, 37);
  EXPECT_EQ(back.geometry.height, 23);
  EXPECT_DOUBLE_EQ(back.geometry.resolution, 0.5);
  EXPECT_EQ(back.cells, w.cells);
}

void expect_load_error(const std::string& path, const std::string& needle) {
  try {
    explore::load_map(path, 1.0);
    FAIL() << path << ": expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(MapImport, BadFilesThrowInputErrorNamingFileAndField) {
  TempDir dir("map_bad");
  write_pgm_p5(dir.file("m.pgm"), kImage);
  write_text(dir.file("nores.yaml"),
             "image: m.pgm\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  expect_load_error(dir.file("nores.yaml"), "resolution");
  write_text(dir.file("noimage.yaml"),
             "resolution: 1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  expect_load_error(dir.file("noimage.yaml"), "image");
  write_text(dir.file("scale.yaml"),
             yaml_text("m.pgm", "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\nmode: scale\n"));
  expect_load_error(dir.file("scale.yaml"), "mode");
  write_text(
      dir.file("yaw.yaml"),
      "image: m.pgm\nresolution: 1\norigin: [0, 0, 0.5]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  expect_load_error(dir.file("yaw.yaml"), "origin");
  write_text(dir.file("trunc.pgm"), "P5\n10 10\n255\n" + std::string(50, static_cast<char>(254)));
  expect_load_error(dir.file("trunc.pgm"), "trunc.pgm");
  write_text(dir.file("png.pgm"), "\x89PNG\r\n\x1a\nxxxxxxxx");
  expect_load_error(dir.file("png.pgm"), "png.pgm");
  write_text(dir.file("p2short.pgm"), "P2\n3 2\n255\n0 254 254\n254\n");
  expect_load_error(dir.file("p2short.pgm"), "p2short.pgm");
  expect_load_error(dir.file("absent.pgm"), "absent.pgm");
  EXPECT_THROW(explore::load_pgm_map(dir.file("m.pgm"), 0.0), InputError);  // bare PGM needs a resolution
}

TEST(MapImport, NodesAreNeverSampledOnOutsideCells) {
  // 40 x 40 map, mostly unknown (205) with a free room and a wall: nodes only in the room.
  TempDir dir("map_nodes");
  std::vector<std::vector<int>> rows(40, std::vector<int>(40, 205));
  for (int r = 10; r < 20; ++r)
    for (int c = 5; c < 25; ++c) rows[r][c] = (c == 24 ? 0 : 254);
  write_pgm_p5(dir.file("room.pgm"), rows);
  const World w = explore::load_pgm_map(dir.file("room.pgm"), 0.5);
  ASSERT_GT(w.count(CellState::Outside), w.count(CellState::Free));
  const auto nodes = explore::sample_nodes(w, 2000, 11);
  for (const auto& n : nodes) {
    int cx, cy;
    ASSERT_TRUE(w.geometry.cell_of(n.x, n.y, cx, cy));
    ASSERT_EQ(w.at(cx, cy), CellState::Free) << "node at (" << n.x << ", " << n.y << ")";
  }
}

// ---- the real maps -------------------------------------------------------------------------------

struct RawPgm {
  int width = 0, height = 0, maxval = 0;
  std::vector<unsigned char> pixels;  // row-major, row 0 at the top
};

/// An independent reader for 8-bit P5 files, to check the importer against.
bool read_raw_p5(const std::string& path, RawPgm& out) {
  const std::string data = explore_test::read_text(path);
  std::size_t pos = 0;
  auto token = [&]() {
    std::string t;
    while (pos < data.size()) {
      const char c = data[pos];
      if (c == '#') {
        while (pos < data.size() && data[pos] != '\n') ++pos;
      } else if (std::isspace(static_cast<unsigned char>(c))) {
        ++pos;
        if (!t.empty()) return t;
      } else {
        t.push_back(c);
        ++pos;
      }
    }
    return t;
  };
  if (token() != "P5") return false;
  out.width = std::stoi(token());
  out.height = std::stoi(token());
  out.maxval = std::stoi(token());  // the single whitespace after maxval is consumed by token()
  const std::size_t n = static_cast<std::size_t>(out.width) * out.height;
  if (out.maxval != 255 || data.size() - pos != n) return false;
  out.pixels.assign(data.begin() + static_cast<long>(pos), data.end());
  return true;
}

class RealMaps : public ::testing::TestWithParam<std::tuple<const char*, int, int>> {};

TEST_P(RealMaps, SizesOutsideCellsAndNodes) {
  const auto [name, width, height] = GetParam();
  const std::string dir = std::string(EXPLORE_SHARED_DIR) + "/data/maps2d";
  if (!explore_test::fs::is_directory(dir)) GTEST_SKIP() << "map folder " << dir << " is absent; skipping real maps";
  const std::string path = dir + "/" + name + ".pgm";
  if (!explore_test::fs::exists(path)) GTEST_SKIP() << path << " is absent";
  RawPgm raw;
  ASSERT_TRUE(read_raw_p5(path, raw)) << path << " is not the 8-bit P5 file the README describes";
  ASSERT_EQ(raw.width, width);
  ASSERT_EQ(raw.height, height);

  const World w = explore::load_pgm_map(path, 0.05);
  ASSERT_EQ(w.geometry.width, width);
  ASSERT_EQ(w.geometry.height, height);
  EXPECT_DOUBLE_EQ(w.geometry.resolution, 0.05);
  // Every pixel: 0 → Occupied, 254 → Free, 205 → Outside (unknown), with image row 0 at the top.
  std::size_t mismatches = 0, unknown = 0;
  for (int row = 0; row < height; ++row)
    for (int cx = 0; cx < width; ++cx) {
      const unsigned char v = raw.pixels[static_cast<std::size_t>(row) * width + cx];
      const CellState expected = v == 0 ? O : v == 254 ? F : v == 205 ? X : CellState{255};
      ASSERT_NE(static_cast<int>(expected), 255) << name << ": unexpected pixel value " << int(v);
      unknown += v == 205;
      mismatches += w.at(cx, height - 1 - row) != expected;
    }
  EXPECT_EQ(mismatches, 0u) << name;
  EXPECT_GT(unknown, 0u);
  EXPECT_EQ(w.count(X), unknown);
  EXPECT_GT(w.count(O), 0u);
  EXPECT_GT(w.count(F), 0u);

  const auto nodes = explore::sample_nodes(w, 3000, 5);
  for (const auto& n : nodes) {
    int cx, cy;
    ASSERT_TRUE(w.geometry.cell_of(n.x, n.y, cx, cy));
    ASSERT_EQ(w.at(cx, cy), F) << name << ": node at (" << n.x << ", " << n.y << ") is not on a free cell";
  }
}

INSTANTIATE_TEST_SUITE_P(Maps2D, RealMaps,
                         ::testing::Values(std::make_tuple("intel", 888, 848), std::make_tuple("aces", 1129, 1134),
                                           std::make_tuple("csail", 1597, 1208)),
                         [](const auto& info) { return std::string(std::get<0>(info.param)); });

}  // namespace
