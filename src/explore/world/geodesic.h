#pragma once
// Travel through the world instead of through walls: shortest paths between sensing poses over the free
// cells of a 2D grid or the free voxels of a 3D one (travel.cost: geodesic, docs/CONFIG.md "Travel").
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "explore/geometry.h"
#include "explore/grid.h"
#include "explore/travel_mode.h"

namespace explore {

/// Geodesic travel costs between every pair of `poses` (row-major n × n, metres): the length of the
/// shortest path from the cell of one pose to the cell of the other through Free cells, 8-connected in
/// 2D and 26-connected in 3D, with steps of 1, √2 or √3 resolutions. A diagonal step is allowed only
/// where every cell it passes is free too, so no path cuts an obstacle's corner or edge. Two poses in
/// the same cell are their Euclidean distance apart; a pose that cannot reach another is +inf from it.
/// Only the ground truth counts: the path goes around walls and objects alike. The table is symmetric
/// and obeys the triangle inequality. Every pose must lie on a Free cell (InputError naming `what`
/// otherwise). Cost: one Dijkstra over the free cells per pose, with a
/// bucket queue (buckets one cell wide, which steps of at least one cell make exact), each
/// stopping once every other pose is settled; sources are spread over `threads` (0 = all cores), and
/// the values do not depend on the thread count.
std::vector<double> geodesic_distance_table(const World& world, const std::vector<Pose>& poses, int threads,
                                            const std::string& what = "nodes");

/// The route geodesic travel takes from `a` to `b`, for drawing: a's position, the centres of the cells
/// of one shortest path between their cells, then b's position. Empty if b cannot be reached from a.
/// Throws InputError as geodesic_distance_table does. Cost: a pass over the world's cells, then one
/// search; for many routes in one world, GeodesicRouter pays the pass once.
std::vector<Pose> geodesic_path(const World& world, const Pose& a, const Pose& b);

/// geodesic_path's routes in one world, its free cells padded once: an episode's routes for drawing or
/// its trace (one per step, for every policy) each paid a pass over the whole map before, most of a
/// truth-travel evaluation of a large SLAM map. Each route is geodesic_path's, bit for bit. The world
/// must outlive the router.
class GeodesicRouter {
 public:
  explicit GeodesicRouter(const World& world);
  GeodesicRouter(GeodesicRouter&&) noexcept;
  GeodesicRouter& operator=(GeodesicRouter&&) noexcept;
  ~GeodesicRouter();
  /// geodesic_path(world, a, b). Cost: one search, resetting only the cells the previous one touched.
  std::vector<Pose> path(const Pose& a, const Pose& b);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The cell offsets (dx, dy, dz) whose centres lie within `inflation` metres of a cell's centre, the
/// cell itself first; just {0, 0, 0} when the radius reaches no other cell. dz is 0 on a plane.
std::vector<std::array<int, 3>> inflation_disc(const GridGeometry& geometry, double inflation);

/// Calls f(n) for every cell n of `geometry` at an offset of `disc` from `cell` that lies in the grid.
template <class F>
void for_each_in_disc(const GridGeometry& geometry, std::uint32_t cell, const std::vector<std::array<int, 3>>& disc,
                      const F& f) {
  int cx, cy, cz;
  geometry.coords(cell, cx, cy, cz);
  for (const auto& o : disc)
    if (geometry.contains(cx + o[0], cy + o[1], cz + o[2])) f(geometry.index(cx + o[0], cy + o[1], cz + o[2]));
}

/// The world as a robot of radius `inflation` metres can drive it (travel.inflation): a copy whose Free
/// cells with a non-Free cell (an obstacle, or Outside) within that radius, centre to centre, are
/// Occupied. The poses such a robot can stand at are its Free cells. Cost: one pass over the non-Free
/// cells, each marking inflation_disc's cells.
World inflate_obstacles(const World& world, double inflation);

/// Travel planned on cells other than the ground truth's (travel.known: belief): the cells of `geometry` a
/// robot may drive through, kept between searches and changed cell by cell, with the steps and rules of
/// geodesic_distance_table. The cell a search starts from need not be open (the robot is there). Cells
/// are `geometry` indices. Each search resets only what the last one touched, so a search that settles
/// little of a large map costs little; the grid itself takes about 2 bytes per cell in 2D, 5 in 3D.
class TravelGrid {
 public:
  /// Every cell closed.
  explicit TravelGrid(const GridGeometry& geometry);
  /// Cell c open where traversable[c] is nonzero (one byte per cell).
  TravelGrid(const GridGeometry& geometry, const std::vector<std::uint8_t>& traversable);
  /// Cell c open where no cell whose centre is within `inflation` metres of c's (c itself included) is
  /// untraversable: the robot's footprint (travel.inflation). 0 is the constructor above.
  TravelGrid(const GridGeometry& geometry, const std::vector<std::uint8_t>& traversable, double inflation);
  TravelGrid(const TravelGrid& other);
  TravelGrid& operator=(const TravelGrid& other);
  TravelGrid(TravelGrid&&) noexcept;
  TravelGrid& operator=(TravelGrid&&) noexcept;
  ~TravelGrid();

  bool open(std::uint32_t cell) const;
  /// Opens or closes one cell; the steps of its neighbours follow. Cost: 9 or 27 cells' steps.
  void set_open(std::uint32_t cell, bool open);
  /// Marks one cell traversable or not: without inflation set_open; with it every cell within the
  /// inflation radius opens or closes with it. Nothing happens where the cell's mark stays.
  void set_traversable(std::uint32_t cell, bool traversable);
  /// set_traversable(c, traversable[c] != 0) for every cell (one byte per cell), in one pass that
  /// skips the cells whose mark stays: what a whole new belief costs where few cells changed.
  void assign_traversable(const std::vector<std::uint8_t>& traversable);
  /// With inflation, a search from a cell the inflation closes may first pass the traversable cells
  /// within the radius of it (the robot leaves the band it stands in).
  /// Costs in metres from `from` to each cell of `to`: +inf where unreachable or farther than `limit`
  /// metres, 0 for `from` itself. Cost: one search, stopped once every target is settled or the limit passed.
  std::vector<double> costs(std::uint32_t from, const std::vector<std::uint32_t>& to, double limit);
  /// The cells of one shortest route from `from` to `to` (both included, in driving order); empty if there
  /// is none within `limit` metres. Summing step_cells' lengths along it, in order, gives exactly the cost
  /// costs() reports, in cells. Cost: one A* search toward `to` (the free-space distance as its
  /// heuristic), which settles a band between the cells rather than a disc around `from`.
  std::vector<std::uint32_t> route(std::uint32_t from, std::uint32_t to, double limit);
  /// For each cell of `to`: the share of the cells of one shortest route from `from` (its first cell not
  /// counted) for which counted[cell] is nonzero (one byte per cell); NaN where costs() gives +inf, 0 for
  /// `from` itself. Cost: one search like costs(), keeping each cell's predecessor, then one walk back
  /// along each route.
  std::vector<double> route_shares(std::uint32_t from, const std::vector<std::uint32_t>& to, double limit,
                                   const std::vector<std::uint8_t>& counted);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The cells a step between neighbouring cells passes (its unit box beside `from`, `to` included) into
/// `passed`; returns the step's length in cells (1, √2 or √3).
double step_cells(const GridGeometry& geometry, std::uint32_t from, std::uint32_t to,
                  std::vector<std::uint32_t>& passed);

}  // namespace explore
