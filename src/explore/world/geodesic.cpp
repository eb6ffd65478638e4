#include "explore/world/geodesic.h"

#include <cmath>
#include <limits>

#include "explore/core/error.h"
#include "explore/core/parallel.h"

namespace explore {

TravelCost parse_travel_cost(const std::string& name, const std::string& field) {
  if (name == "euclidean") return TravelCost::Euclidean;
  if (name == "geodesic") return TravelCost::Geodesic;
  throw InputError(field + " must be euclidean or geodesic, not '" + name + "'");
}

const char* travel_cost_name(TravelCost cost) { return cost == TravelCost::Geodesic ? "geodesic" : "euclidean"; }

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kSqrt2 = 1.41421356237309504880;

/// The free cells with a blocked border of one cell, so that neighbour steps need no bounds checks.
struct PaddedGrid {
  int width = 0, height = 0;  ///< padded size
  std::vector<std::uint8_t> free;
  /// Per cell, the moves allowed out of it: bit k (0-3) a side step to +x, −x, +y, −y; bit 4 + k a
  /// diagonal step to (+x, +y), (+x, −y), (−x, +y), (−x, −y), allowed only with both side cells free.
  std::vector<std::uint8_t> moves;
  std::ptrdiff_t side[4] = {};      ///< index offsets of the side steps, in bit order
  std::ptrdiff_t diagonal[4] = {};  ///< index offsets of the diagonal steps, in bit order
  std::size_t index(int cx, int cy) const {
    return static_cast<std::size_t>(cy + 1) * static_cast<std::size_t>(width) + static_cast<std::size_t>(cx + 1);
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
};

/// Distances (in cells, negated once settled) from `source` until all `targets` target cells are
/// settled; with kParents also each cell's predecessor on its shortest path (for drawing routes).
template <bool kParents>
void dijkstra(const PaddedGrid& g, std::size_t source, std::size_t targets, Search& s) {
  s.dist.assign(g.free.size(), kInf);
  if (kParents) s.parent.assign(g.free.size(), 0);
  for (auto& b : s.bucket) b.clear();
  double* dist = s.dist.data();
  const std::uint8_t* target = s.target.data();
  dist[source] = 0.0;
  s.bucket[0].push_back(static_cast<std::uint32_t>(source));
  const std::uint8_t* moves = g.moves.data();
  std::size_t pending = 1, left = targets;
  for (std::size_t k = 0; pending > 0 && left > 0; ++k) {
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
        dist[to] = nd;
        if (kParents) s.parent[static_cast<std::size_t>(to)] = static_cast<std::uint32_t>(c);
        s.bucket[static_cast<std::size_t>(nd) % 3].push_back(static_cast<std::uint32_t>(to));
        ++pending;
      };
      // The moves out of c, found once per table (PaddedGrid::moves): bits 0-3 side, 4-7 diagonal.
      const std::uint8_t m = moves[c];
      for (int q = 0; q < 4; ++q)
        if (m >> q & 1) relax(c + g.side[q], d + 1.0);
      for (int q = 0; q < 4; ++q)
        if (m >> (4 + q) & 1) relax(c + g.diagonal[q], d + kSqrt2);
    }
    current.clear();
  }
}

/// The world's free cells, padded, with each cell's moves; refuses a 3D world.
PaddedGrid padded_free_cells(const World& world) {
  const GridGeometry& geo = world.geometry;
  if (geo.volumetric())
    throw InputError("travel.cost: geodesic travel is implemented for 2D worlds only (" + world.source + " is 3D)");
  PaddedGrid g;
  g.width = geo.width + 2;
  g.height = geo.height + 2;
  g.free.assign(static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height), 0);
  for (int cy = 0; cy < geo.height; ++cy)
    for (int cx = 0; cx < geo.width; ++cx) g.free[g.index(cx, cy)] = world.at(cx, cy) == CellState::Free;
  const std::ptrdiff_t w = g.width;
  const std::ptrdiff_t side[4] = {1, -1, w, -w};  // +x, -x, +y, -y
  // Diagonal q goes along side x_of[q] and side y_of[q] at once.
  const int x_of[4] = {0, 0, 1, 1}, y_of[4] = {2, 3, 2, 3};
  for (int q = 0; q < 4; ++q) g.side[q] = side[q], g.diagonal[q] = side[x_of[q]] + side[y_of[q]];
  g.moves.assign(g.free.size(), 0);
  for (int cy = 0; cy < geo.height; ++cy)
    for (int cx = 0; cx < geo.width; ++cx) {
      const std::ptrdiff_t c = static_cast<std::ptrdiff_t>(g.index(cx, cy));
      const auto free = [&](std::ptrdiff_t o) { return g.free[static_cast<std::size_t>(c + o)]; };
      std::uint8_t m = 0;
      for (int q = 0; q < 4; ++q) m |= static_cast<std::uint8_t>(free(side[q]) << q);
      for (int q = 0; q < 4; ++q)
        m |= static_cast<std::uint8_t>((free(g.diagonal[q]) & free(side[x_of[q]]) & free(side[y_of[q]])) << (4 + q));
      g.moves[static_cast<std::size_t>(c)] = m;
    }
  return g;
}

/// The padded cell of pose i, which must be free.
std::size_t start_cell(const World& world, const PaddedGrid& g, const Pose& pose, std::size_t i, const std::string& what) {
  int cx, cy;
  if (!world.geometry.cell_of(pose.x, pose.y, cx, cy) || !g.free[g.index(cx, cy)])
    throw InputError(what + ": node " + std::to_string(i) + " does not lie on a free cell of " + world.source +
                     ", so geodesic travel has nowhere to start from");
  return g.index(cx, cy);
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
    dijkstra<false>(g, cell[i], targets, search);
    for (std::size_t j = i + 1; j < n; ++j) {
      const double settled = search.dist[cell[j]];  // negated distance, or still positive / inf: not reached
      double d;
      if (cell[j] == cell[i]) d = distance(poses[i], poses[j]);
      else if (settled < 0) d = -settled * geo.resolution;
      else d = kInf;
      table[i * n + j] = d;
    }
  });
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < i; ++j) table[i * n + j] = table[j * n + i];
  return table;
}

std::vector<Pose> geodesic_path(const World& world, const Pose& a, const Pose& b) {
  const PaddedGrid g = padded_free_cells(world);
  const std::size_t from = start_cell(world, g, a, 0, "path"), to = start_cell(world, g, b, 1, "path");
  if (from == to) return {a, b};
  Search search;
  search.target.assign(g.free.size(), 0);
  search.target[to] = 1;
  dijkstra<true>(g, from, 1, search);
  if (!(search.dist[to] < 0)) return {};
  std::vector<Pose> route = {b};
  for (std::size_t c = search.parent[to]; c != from; c = search.parent[c]) {
    const int cx = static_cast<int>(c % static_cast<std::size_t>(g.width)) - 1;
    const int cy = static_cast<int>(c / static_cast<std::size_t>(g.width)) - 1;
    route.push_back(Pose{world.geometry.cell_center_x(cx), world.geometry.cell_center_y(cy), 0.0});
  }
  route.push_back(a);
  return {route.rbegin(), route.rend()};
}

}  // namespace explore
