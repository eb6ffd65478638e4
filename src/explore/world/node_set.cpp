#include "explore/world/node_set.h"

#include <cmath>
#include <sstream>

#include "explore/core/error.h"
#include "explore/core/rng.h"

namespace explore {

double distance(const Pose2D& a, const Pose2D& b) { return std::hypot(a.x - b.x, a.y - b.y); }

std::vector<Pose2D> sample_nodes(const World2D& world, int count, std::uint64_t seed,
                                 const std::optional<Pose2D>& start) {
  constexpr double kPi = 3.14159265358979323846;
  if (count < 1) throw InputError("nodes: must be at least 1");
  const auto& g = world.geometry;
  std::vector<std::uint32_t> free_cells;
  for (std::uint32_t i = 0; i < world.cells.size(); ++i)
    if (world.cells[i] == CellState::Free) free_cells.push_back(i);
  if (free_cells.empty()) throw InputError(world.source + ": no free cells to place nodes in");
  std::vector<Pose2D> nodes;
  nodes.reserve(count);
  if (start) {
    int cx, cy;
    std::ostringstream where;
    where << "start: pose (" << start->x << ", " << start->y << ") ";
    if (!g.cell_of(start->x, start->y, cx, cy)) throw InputError(where.str() + "is outside the map of " + world.source);
    if (world.at(cx, cy) == CellState::Occupied) throw InputError(where.str() + "is inside an obstacle in " + world.source);
    if (world.at(cx, cy) == CellState::Outside)
      throw InputError(where.str() + "lies in the unknown (outside) part of " + world.source);
    nodes.push_back(*start);
  }
  Rng rng(derive_seed(seed, "nodes"));
  while (static_cast<int>(nodes.size()) < count) {
    const std::uint32_t cell = free_cells[rng.index(free_cells.size())];
    const int cx = static_cast<int>(cell % g.width), cy = static_cast<int>(cell / g.width);
    Pose2D p;
    p.x = g.origin_x + (cx + rng.uniform()) * g.resolution;
    p.y = g.origin_y + (cy + rng.uniform()) * g.resolution;
    p.heading = rng.uniform(-kPi, kPi);
    nodes.push_back(p);
  }
  return nodes;
}

}  // namespace explore
