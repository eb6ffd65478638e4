#pragma once
// Small helpers shared by the test files: temporary directories, file writing, PGM images, hand-built
// worlds. Header only (CMake globs tests/*.cpp, so this is not a translation unit of its own).
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <queue>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "explore/error.h"
#include "explore/episode/instance.h"
#include "explore/world/generator.h"
#include "explore/grid.h"
#include "explore/views.h"

namespace explore_test {

/// π, for the tests that draw or check angles (one definition: the sanitizer builds compile several
/// test files in one unit).
inline constexpr double kPi = 3.14159265358979323846;

namespace fs = std::filesystem;

/// A fresh directory under the system temp dir, removed (with its contents) on destruction. The name
/// includes the process id and a tag, so tests run in parallel by ctest never share one.
class TempDir {
 public:
  explicit TempDir(const std::string& tag) {
    static int counter = 0;
    path_ = fs::temp_directory_path() /
            ("explore_tests_" + tag + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

/// Runs f and expects an InputError whose message contains `part`.
template <class F>
void expect_input_error(F&& f, const std::string& part) {
  try {
    f();
    ADD_FAILURE() << "no InputError; expected one containing: " << part;
  } catch (const explore::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

inline void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path);
}

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The lines of a JSON-lines file (episodes.jsonl), parsed.
inline std::vector<nlohmann::json> read_jsonl(const std::string& path) {
  std::vector<nlohmann::json> out;
  std::istringstream lines(read_text(path));
  std::string line;
  while (std::getline(lines, line))
    if (!line.empty()) out.push_back(nlohmann::json::parse(line));
  return out;
}

#ifdef EXPLORE_BINARY
/// Runs `explore <args>` with stdout and stderr to dir/out.txt and dir/err.txt; returns the exit status.
inline int run_explore(const TempDir& dir, const std::string& args) {
  const std::string cmd = std::string("'") + EXPLORE_BINARY + "' " + args + " >'" + dir.file("out.txt") + "' 2>'" +
                          dir.file("err.txt") + "'";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}
#endif

/// Writes an 8-bit binary PGM (P5). `rows[0]` is the top row of the image.
inline void write_pgm_p5(const std::string& path, const std::vector<std::vector<int>>& rows, int maxval = 255) {
  const int h = static_cast<int>(rows.size()), w = static_cast<int>(rows.at(0).size());
  std::ofstream out(path, std::ios::binary);
  out << "P5\n# written by explore_tests\n" << w << " " << h << "\n" << maxval << "\n";
  for (const auto& row : rows)
    for (int v : row) {
      if (maxval < 256) {
        out.put(static_cast<char>(v));
      } else {
        out.put(static_cast<char>((v >> 8) & 0xFF));
        out.put(static_cast<char>(v & 0xFF));
      }
    }
  if (!out) throw std::runtime_error("cannot write " + path);
}

/// A 12 x 10 m floor plan at 0.2 m per pixel (60 x 50 pixels): outer walls, two inner walls with doors,
/// a pillar, and an unmapped strip along the top (grey pixels: Outside cells, where rays stop). The
/// imported map of the planner's and the ROS nodes' end-to-end tests.
inline void write_floor_plan(const std::string& path) {
  const int w = 60, h = 50;
  std::vector<std::vector<int>> rows(h, std::vector<int>(w, 254));
  for (int row = 0; row < h; ++row)
    for (int col = 0; col < w; ++col) {
      const int cy = h - 1 - row;
      const bool outer = col == 0 || col == w - 1 || cy == 0 || cy == h - 8;
      const bool wall_a = col == 22 && !(cy >= 10 && cy < 15);
      const bool wall_b = cy == 25 && col > 22 && !(col >= 40 && col < 45);
      const bool pillar = col >= 8 && col < 11 && cy >= 30 && cy < 33;
      if (cy > h - 8)
        rows[row][col] = 128;  // unknown in the map
      else if (outer || wall_a || wall_b || pillar)
        rows[row][col] = 0;
    }
  write_pgm_p5(path, rows);
}

/// A 30 x 20 m map at 0.5 m per cell (60 x 40 PGM rows, 254 free, 0 occupied) split by a wall at
/// column 30 with one door in its top 4 rows, and a small block to see: the walled map of the
/// geodesic and belief-travel evaluations.
inline std::vector<std::vector<int>> walled_map_rows() {
  std::vector<std::vector<int>> rows(40, std::vector<int>(60, 254));
  for (int row = 0; row < 40; ++row) {
    rows[row][30] = row < 4 ? 254 : 0;  // the door is at the top
    if (row >= 25 && row < 28) rows[row][10] = rows[row][11] = 0;
  }
  return rows;
}

/// Shortest paths in cells from cell `source` (index y·w + x) of a w × h grid by a binary-heap
/// Dijkstra, moves written out one by one: a side step costs 1, a diagonal one √2 and needs both cells
/// beside it open. `open(x, y)` says which cells of the grid may be entered; +inf if unreachable.
template <class Open>
std::vector<double> heap_dijkstra_2d(int w, int h, Open open, int source) {
  auto free = [&](int x, int y) { return x >= 0 && y >= 0 && x < w && y < h && open(x, y); };
  std::vector<double> dist(static_cast<std::size_t>(w * h), INFINITY);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  dist[static_cast<std::size_t>(source)] = 0;
  queue.push({0.0, source});
  while (!queue.empty()) {
    const auto [d, c] = queue.top();
    queue.pop();
    if (d > dist[static_cast<std::size_t>(c)]) continue;
    const int x = c % w, y = c / w;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if ((dx == 0 && dy == 0) || !free(x + dx, y + dy)) continue;
        if (dx != 0 && dy != 0 && !(free(x + dx, y) && free(x, y + dy))) continue;
        const double nd = d + (dx != 0 && dy != 0 ? std::sqrt(2.0) : 1.0);
        const int to = (y + dy) * w + x + dx;
        if (nd < dist[static_cast<std::size_t>(to)]) dist[static_cast<std::size_t>(to)] = nd, queue.push({nd, to});
      }
  }
  return dist;
}

/// Writes an ASCII PGM (P2). `rows[0]` is the top row of the image.
inline void write_pgm_p2(const std::string& path, const std::vector<std::vector<int>>& rows, int maxval = 255) {
  const int h = static_cast<int>(rows.size()), w = static_cast<int>(rows.at(0).size());
  std::ostringstream out;
  out << "P2\n# written by explore_tests\n" << w << " " << h << "\n" << maxval << "\n";
  for (const auto& row : rows) {
    for (int v : row) out << v << " ";
    out << "\n";
  }
  write_text(path, out.str());
}

/// An all-free world of w x h cells at `resolution`, origin (0, 0).
/// Sizes of the connected components of cells in `state`, largest first: face neighbours (4 in 2D, 6
/// in 3D), or with `diagonal` every neighbour around (8 in 2D, 26 in 3D).
inline std::vector<std::size_t> component_sizes(const explore::World& w, explore::CellState state, bool diagonal) {
  const auto& g = w.geometry;
  std::vector<std::uint8_t> seen(w.cells.size(), 0);
  std::vector<std::size_t> sizes;
  std::vector<std::uint32_t> stack;
  for (std::uint32_t i = 0; i < w.cells.size(); ++i) {
    if (w.cells[i] != state || seen[i]) continue;
    std::size_t n = 0;
    seen[i] = 1;
    stack.push_back(i);
    while (!stack.empty()) {
      const std::uint32_t j = stack.back();
      stack.pop_back();
      ++n;
      int x, y, z;
      g.coords(j, x, y, z);
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            if ((dx != 0) + (dy != 0) + (dz != 0) != 1 && !diagonal) continue;
            if (!g.contains(x + dx, y + dy, z + dz)) continue;
            const std::uint32_t k = g.index(x + dx, y + dy, z + dz);
            if (w.cells[k] == state && !seen[k]) seen[k] = 1, stack.push_back(k);
          }
    }
    sizes.push_back(n);
  }
  std::sort(sizes.rbegin(), sizes.rend());
  return sizes;
}

inline explore::World free_world(int w, int h, double resolution = 1.0) {
  explore::World world;
  world.geometry.width = w;
  world.geometry.height = h;
  world.geometry.resolution = resolution;
  world.cells.assign(world.geometry.size(), explore::CellState::Free);
  world.source = "test world";
  return world;
}

inline void set_cell(explore::World& w, int cx, int cy, explore::CellState s) { w.cells[w.geometry.index(cx, cy)] = s; }

/// An all-free 3D world of nx x ny x nz voxels at `resolution`, origin (0, 0, 0).
inline explore::World free_world_3d(int nx, int ny, int nz, double resolution) {
  explore::World world;
  world.geometry.width = nx;
  world.geometry.height = ny;
  world.geometry.depth = nz;
  world.geometry.dims = 3;
  world.geometry.resolution = resolution;
  world.cells.assign(world.geometry.size(), explore::CellState::Free);
  world.source = "test world 3d";
  return world;
}

/// Marks every voxel whose centre lies in the axis-aligned box [lo, hi] (metres).
inline void fill_box(explore::World& w, double x0, double y0, double z0, double x1, double y1, double z1,
                     explore::CellState s = explore::CellState::Occupied) {
  const auto& g = w.geometry;
  for (int cz = 0; cz < g.depth; ++cz)
    for (int cy = 0; cy < g.height; ++cy)
      for (int cx = 0; cx < g.width; ++cx) {
        const double x = g.cell_center_x(cx), y = g.cell_center_y(cy), z = g.cell_center_z(cz);
        if (x >= x0 && x <= x1 && y >= y0 && y <= y1 && z >= z0 && z <= z1) w.cells[g.index(cx, cy, cz)] = s;
      }
}

/// A generated size x size world (1 m cells) with `nodes` sampled nodes seen by a 90-degree laser of
/// `rays` rays and `range` metres: a small 2D problem instance.
inline explore::ProblemInstance laser_instance(const std::string& generator, int size, std::uint64_t seed, int nodes,
                                               int rays, double range) {
  explore::GeneratorConfig g(generator);
  g.width = size;
  g.height = size;
  auto world = std::make_shared<const explore::World>(explore::generate_world(g, seed));
  explore::LaserConfig laser;
  laser.fov_deg = 90;
  laser.rays = rays;
  laser.range = range;
  return explore::build_instance(world, explore::sample_nodes(*world, nodes, seed + 100), laser, "test instance");
}

}  // namespace explore_test
