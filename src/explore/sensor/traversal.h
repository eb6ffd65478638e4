#pragma once
// Exact grid traversal (Amanatides & Woo, "A Fast Voxel Traversal Algorithm", 1987).
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "explore/world/grid.h"

namespace explore {

/// Visits, in order, every cell of `g` that the segment from metric point (x, y) in unit direction
/// (dx, dy) with length `length` (metres) passes through, starting with the cell containing (x, y).
/// `visit(cx, cy)` returns false to stop; a `visit(cx, cy, t)` also gets the distance t (metres) at which
/// the ray enters the cell (0 for the first). Stops at the grid border. Cost: O(cells visited).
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
  double t = 0.0;
  for (;;) {
    if constexpr (std::is_invocable_v<Visit, int, int, double>) {
      if (!visit(cx, cy, t * g.resolution)) return;
    } else {
      if (!visit(cx, cy)) return;
    }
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

/// 3D version: visits every voxel that the segment from (x, y, z) in unit direction (dx, dy, dz) with
/// length `length` passes through, starting with the voxel containing the origin (nothing if the origin
/// is outside the grid). `visit(cx, cy, cz, t)` gets the distance t (metres) at which the ray enters the
/// voxel (0 for the first) and returns false to stop. Stops at the grid border.
template <class Visit>
void traverse_ray_3d(const GridGeometry& g, double x, double y, double z, double dx, double dy, double dz,
                     double length, Visit&& visit) {
  const double gx = g.to_grid_x(x), gy = g.to_grid_y(y), gz = g.to_grid_z(z);
  const double max_t = length / g.resolution;
  int c[3] = {static_cast<int>(std::floor(gx)), static_cast<int>(std::floor(gy)), static_cast<int>(std::floor(gz))};
  if (!g.contains(c[0], c[1], c[2])) return;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double o[3] = {gx, gy, gz}, d[3] = {dx, dy, dz};
  int step[3];
  double delta[3], next[3];
  for (int k = 0; k < 3; ++k) {
    step[k] = d[k] > 0 ? 1 : -1;
    delta[k] = d[k] != 0 ? std::abs(1.0 / d[k]) : kInf;
    next[k] = d[k] != 0 ? (d[k] > 0 ? (c[k] + 1 - o[k]) : (o[k] - c[k])) * delta[k] : kInf;
  }
  double t = 0.0;
  for (;;) {
    if (!visit(c[0], c[1], c[2], t * g.resolution)) return;
    const int k = next[0] < next[1] ? (next[0] < next[2] ? 0 : 2) : (next[1] < next[2] ? 1 : 2);
    t = next[k];
    next[k] += delta[k];
    c[k] += step[k];
    if (t >= max_t || !g.contains(c[0], c[1], c[2])) return;
  }
}

}  // namespace explore
