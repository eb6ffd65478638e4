#pragma once
// Exact grid traversal (Amanatides & Woo, "A Fast Voxel Traversal Algorithm", 1987).
#include <cmath>
#include <cstdint>
#include <limits>

#include "explore/world/grid.h"

namespace explore {

/// Visits, in order, every cell of `g` that the segment from metric point (x, y) in unit direction
/// (dx, dy) with length `length` (metres) passes through, starting with the cell containing (x, y).
/// `visit(cx, cy)` returns false to stop. Stops at the grid border. Cost: O(cells visited).
template <class Visit>
void traverse_ray(const GridGeometry& g, double x, double y, double dx, double dy, double length, Visit&& visit) {
  const double gx = g.to_grid_x(x), gy = g.to_grid_y(y);
  const double max_t = length / g.resolution;  // in cell units
  int cx = static_cast<int>(std::floor(gx)), cy = static_cast<int>(std::floor(gy));
  if (!g.contains(cx, cy)) return;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const int step_x = dx > 0 ? 1 : -1, step_y = dy > 0 ? 1 : -1;
  const double delta_x = dx != 0 ? std::abs(1.0 / dx) : kInf;
  const double delta_y = dy != 0 ? std::abs(1.0 / dy) : kInf;
  double next_x = dx != 0 ? (dx > 0 ? (cx + 1 - gx) : (gx - cx)) * delta_x : kInf;
  double next_y = dy != 0 ? (dy > 0 ? (cy + 1 - gy) : (gy - cy)) * delta_y : kInf;
  for (;;) {
    if (!visit(cx, cy)) return;
    double t;
    if (next_x < next_y) {
      t = next_x;
      next_x += delta_x;
      cx += step_x;
    } else {
      t = next_y;
      next_y += delta_y;
      cy += step_y;
    }
    if (t >= max_t || !g.contains(cx, cy)) return;
  }
}

}  // namespace explore
