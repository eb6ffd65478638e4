#include "explore/world/geodesic.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <type_traits>

#include "explore/error.h"
#include "explore/core/parallel.h"

namespace explore {

TravelKnown parse_travel_known(const std::string& name, const std::string& field) {
  if (name == "truth") return TravelKnown::Truth;
  if (name == "belief") return TravelKnown::Belief;
  throw InputError(field + " must be truth or belief, not '" + name + "'");
}

TravelCost parse_travel_cost(const std::string& name, const std::string& field) {
  if (name == "euclidean") return TravelCost::Euclidean;
  if (name == "geodesic") return TravelCost::Geodesic;
  throw InputError(field + " must be euclidean or geodesic, not '" + name + "'");
}

const char* travel_cost_name(TravelCost cost) { return cost == TravelCost::Geodesic ? "geodesic" : "euclidean"; }

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// The free cells with a blocked border of one cell, so that steps need no bounds checks, and the
/// steps a cell allows: 8 in 2D (4 side, 4 diagonal), 26 in 3D. A step of k unit components is allowed
/// when every cell it passes, the 2^k − 1 cells of its unit box beside the start, is free, so that no
/// step cuts an obstacle's edge or corner.
struct PaddedGrid {
  int width = 0, height = 0, depth = 1;  ///< padded size (depth 1 in 2D)
  std::vector<std::uint8_t> free;
  /// Per cell, bit q set: step q is allowed. One byte per cell in 2D (the search reads it for every
  /// cell it settles, and four bytes made the 2D search about 1.2 times slower), four in 3D.
  std::vector<std::uint8_t> moves8;
  std::vector<std::uint32_t> moves26;
  int steps = 0;
  std::ptrdiff_t offset[26] = {};  ///< index offset of step q
  /// Per step, the offsets of the cells its unit box adds beside the start: the cells it passes.
  std::vector<std::vector<std::ptrdiff_t>> passes;
  /// Inverse of index(): the grid cell of padded cell c (-1 or the size on the padding).
  void coords(std::size_t c, int& cx, int& cy, int& cz) const {
    const auto w = static_cast<std::size_t>(width), h = static_cast<std::size_t>(height);
    cx = static_cast<int>(c % w) - 1;
    cy = static_cast<int>(c / w % h) - 1;
    cz = depth > 1 ? static_cast<int>(c / (w * h)) - 1 : 0;
  }
  std::size_t index(int cx, int cy, int cz) const {
    const int pz = depth == 1 ? 0 : cz + 1;
    return (static_cast<std::size_t>(pz) * static_cast<std::size_t>(height) + static_cast<std::size_t>(cy + 1)) *
               static_cast<std::size_t>(width) +
           static_cast<std::size_t>(cx + 1);
  }
};

/// Per-thread search state, reused over sources. `target` flags the cells the current search waits
/// for; a settled cell's distance is stored negated, so that one array answers both "how far" and
/// "final yet".
struct Search {
  std::vector<double> dist;
  std::vector<std::uint8_t> target;
  std::vector<std::uint32_t> bucket[3];
  std::vector<std::uint32_t> parent;  ///< the cell each cell was last reached from (kParents searches)
  /// kSparse searches: the cells whose dist the last search wrote, reset by the next one instead of the
  /// whole array (a belief-travel search often settles a small part of a large map).
  std::vector<std::uint32_t> touched;
  /// astar(): its open list, a binary heap.
  struct Open {
    double f, g;
    std::uint32_t cell;
  };
  std::vector<Open> heap;
};

/// The length of a step of `components` unit components: 1, √2 or √3 cells.
constexpr double unit_step_length(int components) {
  return components == 1 ? 1.0 : components == 2 ? 1.41421356237309504880 : 1.73205080756887729353;
}

/// The length of step q: the steps come side ones first (4 in 2D, 6 in 3D), then those of two unit
/// components (4, 12), then of three (8 in 3D). A constant once the step loop is unrolled.
constexpr double step_length(int q, int steps) {
  if (steps == 8) return unit_step_length(q < 4 ? 1 : 2);
  return unit_step_length(q < 6 ? 1 : q < 18 ? 2 : 3);
}

/// Distances (in cells, negated once settled) from `source` until all `targets` target cells are
/// settled or every cell within `limit` cells is; with kParents also each cell's predecessor on its
/// shortest path (for drawing and driving routes). kSteps = g.steps.
template <bool kParents, int kSteps, bool kSparse = false>
void dijkstra(const PaddedGrid& g, std::size_t source, std::size_t targets, Search& s, double limit = kInf) {
  if constexpr (kSparse) {
    if (s.dist.size() != g.free.size()) s.dist.assign(g.free.size(), kInf), s.touched.clear();
    for (std::uint32_t c : s.touched) s.dist[c] = kInf;
    s.touched.clear();
    s.touched.push_back(static_cast<std::uint32_t>(source));
    // parent is read only along a route this search settled, so stale entries elsewhere never matter.
    if (kParents && s.parent.size() != g.free.size()) s.parent.assign(g.free.size(), 0);
  } else {
    s.dist.assign(g.free.size(), kInf);
    if (kParents) s.parent.assign(g.free.size(), 0);
  }
  for (auto& b : s.bucket) b.clear();
  double* dist = s.dist.data();
  const std::uint8_t* target = s.target.data();
  dist[source] = 0.0;
  s.bucket[0].push_back(static_cast<std::uint32_t>(source));
  using Mask = std::conditional_t<kSteps == 8, std::uint8_t, std::uint32_t>;
  const Mask* moves;
  if constexpr (kSteps == 8)
    moves = g.moves8.data();
  else
    moves = g.moves26.data();
  // A local copy: the stores into dist below could alias the grid's tables for the compiler.
  std::ptrdiff_t offset[kSteps];
  for (int q = 0; q < kSteps; ++q) offset[q] = g.offset[q];
  std::size_t pending = 1, left = targets;
  for (std::size_t k = 0; pending > 0 && left > 0 && static_cast<double>(k) <= limit; ++k) {
    std::vector<std::uint32_t>& current = s.bucket[k % 3];
    // Every entry of bucket k is final: relaxing from d >= k adds at least one cell, into a later bucket.
    for (std::size_t e = 0; e < current.size(); ++e) {
      const std::ptrdiff_t c = current[e];
      --pending;
      const double d = dist[c];
      if (d < 0 || static_cast<std::size_t>(d) != k) continue;  // settled already, or a stale entry
      dist[c] = -d;  // the source's -0.0 is never relaxed again either: nothing is nearer than 0
      if (target[c] && --left == 0) break;
      auto relax = [&](std::ptrdiff_t to, double nd) {
        if (!(dist[to] > nd)) return;  // settled (negative) or at least as near
        if constexpr (kSparse)
          if (dist[to] == kInf) s.touched.push_back(static_cast<std::uint32_t>(to));
        dist[to] = nd;
        if (kParents) s.parent[static_cast<std::size_t>(to)] = static_cast<std::uint32_t>(c);
        s.bucket[static_cast<std::size_t>(nd) % 3].push_back(static_cast<std::uint32_t>(to));
        ++pending;
      };
      // The steps out of c, found once per table (PaddedGrid::moves). A loop of a fixed length (8 or
      // 26), unrolled so that each step's length is a constant: looping over the set bits instead made
      // the 2D search 1.26 times slower (BM_GeodesicAllPairs), and left to itself the compiler kept the
      // loop of the sparse search, spilling each sum to the stack (a third of BM_PlannerNewMap's search).
      const std::uint32_t m = moves[c];
#pragma GCC unroll 26
      for (int q = 0; q < kSteps; ++q)
        if (m >> q & 1) relax(c + offset[q], d + step_length(q, kSteps));
    }
    current.clear();
  }
}

/// A lower bound, in cells, on any route between padded cells a and b: the shortest path of steps with
/// no cell closed (octile in 2D, its 26-neighbour form in 3D), shrunk by a relative 1e-9 so that the
/// rounding of the sums never makes it overestimate. It is consistent: no step shortens it by more than
/// the step's length, with a margin of 1e-9 of the step, far above rounding.
double free_space_cells(const PaddedGrid& g, std::size_t a, std::size_t b) {
  int ax, ay, az, bx, by, bz;
  g.coords(a, ax, ay, az);
  g.coords(b, bx, by, bz);
  int d[3] = {std::abs(ax - bx), std::abs(ay - by), std::abs(az - bz)};
  std::sort(d, d + 3);  // d[2] the largest
  const double cells = static_cast<double>(d[2] - d[1]) + unit_step_length(2) * static_cast<double>(d[1] - d[0]) +
                       unit_step_length(3) * static_cast<double>(d[0]);
  return cells * (1.0 - 1e-9);
}

/// The route search: A* from `source` to `target` with free_space_cells as its heuristic, so that it
/// settles a band toward the target instead of a disc around the source (a robot replanning after each
/// contact with an unseen wall searches again and again, and Dijkstra made those searches 48% of a
/// belief-travel evaluation). Same steps, lengths and dist convention as dijkstra<true, kSteps, true>,
/// whose cost it equals: a cell is settled with the least sum over its predecessors, as there, since the
/// heuristic is consistent. Among routes of equal length it may take another one. Stops once the
/// target is settled or the least f passes `limit` cells (the target is then farther).
template <int kSteps>
void astar(const PaddedGrid& g, std::size_t source, std::size_t target, Search& s, double limit) {
  if (s.dist.size() != g.free.size()) s.dist.assign(g.free.size(), kInf), s.touched.clear();
  for (std::uint32_t c : s.touched) s.dist[c] = kInf;
  s.touched.clear();
  if (s.parent.size() != g.free.size()) s.parent.assign(g.free.size(), 0);
  // Least f first; on a tie the deeper entry (larger g), which reaches the target sooner; then the cell.
  auto later = [](const Search::Open& x, const Search::Open& y) {
    if (x.f != y.f) return x.f > y.f;
    if (x.g != y.g) return x.g < y.g;
    return x.cell > y.cell;
  };
  s.heap.clear();
  double* dist = s.dist.data();
  dist[source] = 0.0;
  s.touched.push_back(static_cast<std::uint32_t>(source));
  s.heap.push_back({free_space_cells(g, source, target), 0.0, static_cast<std::uint32_t>(source)});
  using Mask = std::conditional_t<kSteps == 8, std::uint8_t, std::uint32_t>;
  const Mask* moves;
  if constexpr (kSteps == 8)
    moves = g.moves8.data();
  else
    moves = g.moves26.data();
  while (!s.heap.empty()) {
    std::pop_heap(s.heap.begin(), s.heap.end(), later);
    const Search::Open top = s.heap.back();
    s.heap.pop_back();
    if (top.f > limit) break;
    const std::ptrdiff_t c = top.cell;
    const double d = dist[c];
    if (d < 0 || d != top.g) continue;  // settled already, or a stale entry
    dist[c] = -d;
    if (static_cast<std::size_t>(c) == target) break;
    const std::uint32_t m = moves[c];
    for (int q = 0; q < kSteps; ++q) {
      if (!(m >> q & 1)) continue;
      const std::ptrdiff_t to = c + g.offset[q];
      const double nd = d + step_length(q, kSteps);
      if (!(dist[to] > nd)) continue;  // settled (negative) or at least as near
      if (dist[to] == kInf) s.touched.push_back(static_cast<std::uint32_t>(to));
      dist[to] = nd;
      s.parent[static_cast<std::size_t>(to)] = static_cast<std::uint32_t>(c);
      s.heap.push_back(
          {nd + free_space_cells(g, static_cast<std::size_t>(to), target), nd, static_cast<std::uint32_t>(to)});
      std::push_heap(s.heap.begin(), s.heap.end(), later);
    }
  }
}

/// Finds the steps out of padded cell c (those whose cells are all free); the cell itself need not be.
void update_moves(PaddedGrid& g, std::size_t c) {
  std::uint32_t m = 0;
  for (int q = 0; q < g.steps; ++q) {
    bool clear = true;
    for (std::ptrdiff_t o : g.passes[static_cast<std::size_t>(q)])
      clear &= g.free[static_cast<std::size_t>(static_cast<std::ptrdiff_t>(c) + o)] != 0;
    m |= static_cast<std::uint32_t>(clear) << q;
  }
  if (g.steps == 26)
    g.moves26[c] = m;
  else
    g.moves8[c] = static_cast<std::uint8_t>(m);
}

/// The cells `open(cx, cy, cz)` lets a robot through, padded, with each cell's steps.
template <typename Open>
PaddedGrid padded_cells(const GridGeometry& geo, Open open) {
  const bool volumetric = geo.volumetric();
  PaddedGrid g;
  g.width = geo.width + 2;
  g.height = geo.height + 2;
  g.depth = volumetric ? geo.depth + 2 : 1;
  g.free.assign(
      static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height) * static_cast<std::size_t>(g.depth), 0);
  for (int cz = 0; cz < geo.depth; ++cz)
    for (int cy = 0; cy < geo.height; ++cy)
      for (int cx = 0; cx < geo.width; ++cx) g.free[g.index(cx, cy, cz)] = open(cx, cy, cz);
  // The steps, side ones first; each with the offsets of the cells its unit box adds beside the start.
  const std::ptrdiff_t unit[3] = {1, g.width, static_cast<std::ptrdiff_t>(g.width) * g.height};
  std::vector<std::vector<std::ptrdiff_t>>& passes = g.passes;
  for (int components = 1; components <= (volumetric ? 3 : 2); ++components)
    for (int dz = volumetric ? -1 : 0; dz <= (volumetric ? 1 : 0); ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int d[3] = {dx, dy, dz};
          if ((dx != 0) + (dy != 0) + (dz != 0) != components) continue;
          std::vector<std::ptrdiff_t> cells;  // every nonempty subset of the step's components
          for (int subset = 1; subset < 8; ++subset) {
            std::ptrdiff_t o = 0;
            bool ok = true;
            for (int a = 0; a < 3; ++a)
              if (subset >> a & 1) ok &= d[a] != 0, o += d[a] * unit[a];
            if (ok) cells.push_back(o);
          }
          g.offset[g.steps] = dx * unit[0] + dy * unit[1] + dz * unit[2];
          passes.push_back(std::move(cells));
          ++g.steps;
        }
  if (volumetric)
    g.moves26.assign(g.free.size(), 0);
  else
    g.moves8.assign(g.free.size(), 0);
  for (int cz = 0; cz < geo.depth; ++cz)
    for (int cy = 0; cy < geo.height; ++cy)
      for (int cx = 0; cx < geo.width; ++cx) update_moves(g, g.index(cx, cy, cz));
  return g;
}

/// The world's free cells, padded, with each cell's steps.
PaddedGrid padded_free_cells(const World& world) {
  return padded_cells(world.geometry,
                      [&world](int cx, int cy, int cz) { return world.at(cx, cy, cz) == CellState::Free; });
}

/// The padded cell of pose i, which must be free.
std::size_t start_cell(const World& world, const PaddedGrid& g, const Pose& pose, std::size_t i,
                       const std::string& what) {
  int cx, cy, cz = 0;
  const bool inside = world.geometry.volumetric() ? world.geometry.cell_of(pose.x, pose.y, pose.z, cx, cy, cz)
                                                  : world.geometry.cell_of(pose.x, pose.y, cx, cy);
  if (!inside || !g.free[g.index(cx, cy, cz)])
    throw InputError(what + ": node " + std::to_string(i) + " does not lie on a free cell of " + world.source +
                     ", so geodesic travel has nowhere to start from");
  return g.index(cx, cy, cz);
}

}  // namespace

std::vector<double> geodesic_distance_table(const World& world, const std::vector<Pose>& poses, int threads,
                                            const std::string& what) {
  const GridGeometry& geo = world.geometry;
  const PaddedGrid g = padded_free_cells(world);
  const std::size_t n = poses.size();
  std::vector<std::size_t> cell(n);
  for (std::size_t i = 0; i < n; ++i) cell[i] = start_cell(world, g, poses[i], i, what);
  std::vector<double> table(n * n, 0.0);
  // Row i holds the searches' results for j > i; the lower half mirrors it, so the table is symmetric
  // bit for bit (a path summed from its other end could differ in the last bit).
  parallel_for(n, threads, [&](std::size_t i) {
    thread_local Search search;
    search.target.assign(g.free.size(), 0);
    std::size_t targets = 0;
    for (std::size_t j = i + 1; j < n; ++j)
      if (!search.target[cell[j]]) search.target[cell[j]] = 1, ++targets;
    if (g.steps == 8)
      dijkstra<false, 8>(g, cell[i], targets, search);
    else
      dijkstra<false, 26>(g, cell[i], targets, search);
    for (std::size_t j = i + 1; j < n; ++j) {
      const double settled = search.dist[cell[j]];  // negated distance, or still positive / inf: not reached
      double d;
      if (cell[j] == cell[i])
        d = distance(poses[i], poses[j]);
      else if (settled < 0)
        d = -settled * geo.resolution;
      else
        d = kInf;
      table[i * n + j] = d;
    }
  });
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < i; ++j) table[i * n + j] = table[j * n + i];
  return table;
}

struct GeodesicRouter::Impl {
  const World* world;
  PaddedGrid grid;
  Search search;
};

GeodesicRouter::GeodesicRouter(const World& world) : impl_(std::make_unique<Impl>()) {
  impl_->world = &world;
  impl_->grid = padded_free_cells(world);
  impl_->search.target.assign(impl_->grid.free.size(), 0);
}
GeodesicRouter::GeodesicRouter(GeodesicRouter&&) noexcept = default;
GeodesicRouter& GeodesicRouter::operator=(GeodesicRouter&&) noexcept = default;
GeodesicRouter::~GeodesicRouter() = default;

std::vector<Pose> GeodesicRouter::path(const Pose& a, const Pose& b) {
  const World& world = *impl_->world;
  const PaddedGrid& g = impl_->grid;
  Search& search = impl_->search;
  const std::size_t from = start_cell(world, g, a, 0, "path"), to = start_cell(world, g, b, 1, "path");
  if (from == to) return {a, b};
  // The sparse search settles what the full one settles in the same order (only the reset differs), so
  // the parents along the route, and the route, are the same.
  search.target[to] = 1;
  if (g.steps == 8)
    dijkstra<true, 8, true>(g, from, 1, search);
  else
    dijkstra<true, 26, true>(g, from, 1, search);
  search.target[to] = 0;
  if (!(search.dist[to] < 0)) return {};
  std::vector<Pose> route = {b};
  for (std::size_t c = search.parent[to]; c != from; c = search.parent[c]) {
    int cx, cy, cz;
    g.coords(c, cx, cy, cz);
    Pose p{world.geometry.cell_center_x(cx), world.geometry.cell_center_y(cy), 0.0};
    if (g.depth > 1) p.z = world.geometry.cell_center_z(cz);
    route.push_back(p);
  }
  route.push_back(a);
  return {route.rbegin(), route.rend()};
}

std::vector<Pose> geodesic_path(const World& world, const Pose& a, const Pose& b) {
  return GeodesicRouter(world).path(a, b);
}

struct TravelGrid::Impl {
  GridGeometry geometry;
  PaddedGrid grid;
  Search search;
  // Inflation (empty without): the cell offsets within the radius, each cell's traversable mark, and
  // how many untraversable cells lie within the radius of each cell (open where none).
  std::vector<std::array<int, 3>> disc;
  std::vector<std::uint8_t> traversable;
  std::vector<std::uint32_t> near;

  /// Adds `by` to the count of every cell within the radius of `cell`; calls open_changed(n, open)
  /// for each cell whose count reaches or leaves 0.
  template <class F>
  void spread(std::uint32_t cell, int by, const F& open_changed) {
    for_each_in_disc(geometry, cell, disc, [&](std::uint32_t n) {
      const std::uint32_t before = near[n];
      near[n] = static_cast<std::uint32_t>(static_cast<std::int64_t>(before) + by);
      if ((before == 0) != (near[n] == 0)) open_changed(n, near[n] == 0);
    });
  }

  std::size_t padded(std::uint32_t cell) const {
    int cx, cy, cz;
    geometry.coords(cell, cx, cy, cz);
    return grid.index(cx, cy, cz);
  }
  std::uint32_t unpadded(std::size_t c) const {
    int cx, cy, cz;
    grid.coords(c, cx, cy, cz);
    return geometry.index(cx, cy, cz);
  }
  /// One search from `from` until every cell of `to` is settled or `limit` metres are passed (with
  /// kParents also each cell's predecessor), then each(j, padded cell of to[j], its cost in cells: +inf
  /// where unreachable or beyond the limit) for every j, in order.
  template <bool kParents, class F>
  void search_targets(std::uint32_t from, const std::vector<std::uint32_t>& to, double limit, F&& each) {
    std::vector<std::size_t> cells(to.size());
    std::size_t targets = 0;
    for (std::size_t j = 0; j < to.size(); ++j) {
      cells[j] = padded(to[j]);
      if (!search.target[cells[j]]) search.target[cells[j]] = 1, ++targets;
    }
    const double limit_cells = limit / geometry.resolution;
    if (grid.steps == 8)
      dijkstra<kParents, 8, true>(grid, padded(from), targets, search, limit_cells);
    else
      dijkstra<kParents, 26, true>(grid, padded(from), targets, search, limit_cells);
    for (std::size_t j = 0; j < to.size(); ++j) {
      search.target[cells[j]] = 0;
      const double settled = search.dist[cells[j]];
      each(j, cells[j], settled < 0 && -settled <= limit_cells ? -settled : kInf);
    }
  }
};

TravelGrid::TravelGrid(const GridGeometry& geometry) : impl_(std::make_unique<Impl>()) {
  impl_->geometry = geometry;
  impl_->grid = padded_cells(geometry, [](int, int, int) { return false; });
  impl_->search.target.assign(impl_->grid.free.size(), 0);
}

// The inflated constructor with radius 0, which builds the padded grid once (delegating to the
// all-closed one above would build it twice, a full pass over a large map that an online planner's
// first decision pays for).
TravelGrid::TravelGrid(const GridGeometry& geometry, const std::vector<std::uint8_t>& traversable)
    : TravelGrid(geometry, traversable, 0.0) {}

std::vector<std::array<int, 3>> inflation_disc(const GridGeometry& geometry, double inflation) {
  std::vector<std::array<int, 3>> disc = {{0, 0, 0}};
  const double limit = inflation > 0 ? inflation / geometry.resolution : 0.0;
  const int r = static_cast<int>(std::floor(limit)), rz = geometry.volumetric() ? r : 0;
  for (int dz = -rz; dz <= rz; ++dz)
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx)
        if ((dx != 0 || dy != 0 || dz != 0) && std::sqrt(static_cast<double>(dx * dx + dy * dy + dz * dz)) <= limit)
          disc.push_back({dx, dy, dz});
  return disc;
}

World inflate_obstacles(const World& world, double inflation) {
  World out = world;
  const GridGeometry& g = world.geometry;
  const std::vector<std::array<int, 3>> disc = inflation_disc(g, inflation);
  for (std::uint32_t c = 0; c < world.cells.size(); ++c)
    if (world.cells[c] != CellState::Free)
      for_each_in_disc(g, c, disc, [&](std::uint32_t n) {
        if (out.cells[n] == CellState::Free) out.cells[n] = CellState::Occupied;
      });
  return out;
}

TravelGrid::TravelGrid(const GridGeometry& geometry, const std::vector<std::uint8_t>& traversable, double inflation)
    : impl_(std::make_unique<Impl>()) {
  if (traversable.size() != geometry.size()) throw std::logic_error("TravelGrid: one byte per cell expected");
  impl_->geometry = geometry;
  std::vector<std::array<int, 3>> disc = inflation_disc(geometry, inflation);
  if (disc.size() == 1) {  // the radius reaches no other cell's centre
    impl_->grid =
        padded_cells(geometry, [&](int cx, int cy, int cz) { return traversable[geometry.index(cx, cy, cz)] != 0; });
  } else {
    impl_->disc = std::move(disc);
    impl_->traversable.assign(traversable.begin(), traversable.end());
    impl_->near.assign(geometry.size(), 0);
    for (std::uint32_t c = 0; c < traversable.size(); ++c)
      if (!traversable[c]) impl_->spread(c, +1, [](std::uint32_t, bool) {});
    impl_->grid =
        padded_cells(geometry, [&](int cx, int cy, int cz) { return impl_->near[geometry.index(cx, cy, cz)] == 0; });
  }
  impl_->search.target.assign(impl_->grid.free.size(), 0);
}

TravelGrid::TravelGrid(const TravelGrid& o) : impl_(std::make_unique<Impl>(*o.impl_)) {}
TravelGrid& TravelGrid::operator=(const TravelGrid& o) {
  if (this != &o) impl_ = std::make_unique<Impl>(*o.impl_);
  return *this;
}
TravelGrid::TravelGrid(TravelGrid&&) noexcept = default;
TravelGrid& TravelGrid::operator=(TravelGrid&&) noexcept = default;
TravelGrid::~TravelGrid() = default;

bool TravelGrid::open(std::uint32_t cell) const { return impl_->grid.free[impl_->padded(cell)] != 0; }

void TravelGrid::set_open(std::uint32_t cell, bool open) {
  PaddedGrid& g = impl_->grid;
  const std::size_t c = impl_->padded(cell);
  if ((g.free[c] != 0) == open) return;
  g.free[c] = open;
  // The steps of the cell and its neighbours may pass it: the unit box of a step from n holds only
  // neighbours of n. The border's padding cells have no steps to update (nothing starts there).
  update_moves(g, c);
  for (int q = 0; q < g.steps; ++q) {
    const auto n = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(c) - g.offset[q]);
    int cx, cy, cz;
    g.coords(n, cx, cy, cz);
    if (impl_->geometry.contains(cx, cy, cz)) update_moves(g, n);
  }
}

void TravelGrid::set_traversable(std::uint32_t cell, bool traversable) {
  if (impl_->disc.empty()) return set_open(cell, traversable);
  if ((impl_->traversable[cell] != 0) == traversable) return;
  impl_->traversable[cell] = traversable;
  impl_->spread(cell, traversable ? -1 : +1, [this](std::uint32_t n, bool open) { set_open(n, open); });
}

void TravelGrid::assign_traversable(const std::vector<std::uint8_t>& traversable) {
  Impl& m = *impl_;
  if (traversable.size() != m.geometry.size()) throw std::logic_error("TravelGrid: one byte per cell expected");
  if (!m.disc.empty()) {
    for (std::uint32_t c = 0; c < traversable.size(); ++c)
      if ((m.traversable[c] != 0) != (traversable[c] != 0)) set_traversable(c, traversable[c] != 0);
    return;
  }
  // Row by row: the padded index of a row's first cell, then one step along it (no division per cell).
  const GridGeometry& g = m.geometry;
  std::uint32_t c = 0;
  for (int cz = 0; cz < g.depth; ++cz)
    for (int cy = 0; cy < g.height; ++cy) {
      const std::size_t row = m.grid.index(0, cy, cz);
      for (int cx = 0; cx < g.width; ++cx, ++c)
        if ((m.grid.free[row + static_cast<std::size_t>(cx)] != 0) != (traversable[c] != 0))
          set_open(c, traversable[c] != 0);
    }
}

namespace {

/// A robot whose own cell the inflation closes (it stands nearer an obstacle than its radius: an online
/// planner's robot on a map built elsewhere) may leave that band: while one search runs, the traversable
/// cells within the radius of its cell are open. The destructor closes them again.
class LeaveTheBand {
 public:
  LeaveTheBand(TravelGrid& grid, const GridGeometry& g, const std::vector<std::array<int, 3>>& disc,
               const std::vector<std::uint8_t>& traversable, std::uint32_t from)
      : grid_(grid) {
    if (disc.empty() || grid.open(from)) return;
    for_each_in_disc(g, from, disc, [&](std::uint32_t c) {
      if (traversable[c] && !grid.open(c)) grid.set_open(c, true), opened_.push_back(c);
    });
  }
  ~LeaveTheBand() {
    for (std::uint32_t c : opened_) grid_.set_open(c, false);
  }
  LeaveTheBand(const LeaveTheBand&) = delete;
  LeaveTheBand& operator=(const LeaveTheBand&) = delete;

 private:
  TravelGrid& grid_;
  std::vector<std::uint32_t> opened_;
};

}  // namespace

std::vector<double> TravelGrid::costs(std::uint32_t from, const std::vector<std::uint32_t>& to, double limit) {
  const LeaveTheBand leave(*this, impl_->geometry, impl_->disc, impl_->traversable, from);
  std::vector<double> out(to.size(), kInf);
  const double resolution = impl_->geometry.resolution;
  impl_->search_targets<false>(from, to, limit, [&](std::size_t j, std::size_t, double cells) {
    out[j] = to[j] == from ? 0.0 : cells * resolution;
  });
  return out;
}

std::vector<std::uint32_t> TravelGrid::route(std::uint32_t from, std::uint32_t to, double limit) {
  if (from == to) return {from};
  const LeaveTheBand leave(*this, impl_->geometry, impl_->disc, impl_->traversable, from);
  Impl& m = *impl_;
  const std::size_t source = m.padded(from), target = m.padded(to);
  const double limit_cells = limit / m.geometry.resolution;
  if (m.grid.steps == 8)
    astar<8>(m.grid, source, target, m.search, limit_cells);
  else
    astar<26>(m.grid, source, target, m.search, limit_cells);
  if (!(m.search.dist[target] < 0) || -m.search.dist[target] > limit_cells) return {};
  std::vector<std::uint32_t> cells = {to};
  for (std::size_t c = m.search.parent[target]; c != source; c = m.search.parent[c]) cells.push_back(m.unpadded(c));
  cells.push_back(from);
  return {cells.rbegin(), cells.rend()};
}

std::vector<double> TravelGrid::route_shares(std::uint32_t from, const std::vector<std::uint32_t>& to, double limit,
                                             const std::vector<std::uint8_t>& counted) {
  if (counted.size() != impl_->geometry.size()) throw std::logic_error("TravelGrid: one byte per cell expected");
  const LeaveTheBand leave(*this, impl_->geometry, impl_->disc, impl_->traversable, from);
  Impl& m = *impl_;
  const std::size_t source = m.padded(from);
  std::vector<double> out(to.size(), std::numeric_limits<double>::quiet_NaN());
  m.search_targets<true>(from, to, limit, [&](std::size_t j, std::size_t target, double cells) {
    if (to[j] == from) {
      out[j] = 0.0;
    } else if (cells < kInf) {
      std::size_t steps = 0, hits = 0;
      for (std::size_t c = target; c != source; c = m.search.parent[c]) ++steps, hits += counted[m.unpadded(c)] != 0;
      out[j] = static_cast<double>(hits) / static_cast<double>(steps);
    }
  });
  return out;
}

double step_cells(const GridGeometry& geometry, std::uint32_t from, std::uint32_t to,
                  std::vector<std::uint32_t>& passed) {
  int a[3], b[3];
  geometry.coords(from, a[0], a[1], a[2]);
  geometry.coords(to, b[0], b[1], b[2]);
  int d[3], components = 0;
  for (int k = 0; k < 3; ++k) {
    d[k] = b[k] - a[k];
    if (d[k] < -1 || d[k] > 1) throw std::logic_error("step_cells: not a step between neighbouring cells");
    components += d[k] != 0;
  }
  passed.clear();
  for (int subset = 1; subset < 8; ++subset) {
    int c[3] = {a[0], a[1], a[2]};
    bool ok = true;
    for (int k = 0; k < 3; ++k)
      if (subset >> k & 1) ok &= d[k] != 0, c[k] += d[k];
    if (ok) passed.push_back(geometry.index(c[0], c[1], c[2]));
  }
  return unit_step_length(components);
}

}  // namespace explore
