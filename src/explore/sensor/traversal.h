#pragma once
// Exact grid traversal (Amanatides & Woo, "A Fast Voxel Traversal Algorithm", 1987).
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "explore/grid.h"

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
/// is outside the grid), as grid indices (GridGeometry::index). `visit(index, t)` gets the distance t
/// (metres) at which the ray enters the voxel (0 for the first) and returns false to stop; a
/// `visit(index, t, direction)` also gets which face the ray entered the voxel through: 2 k + (1 if it
/// stepped down axis k), or −1 for the first voxel. Stops at the grid border. The index and each axis's
/// distance to the border are kept per step, not recomputed (what building a camera view spends its
/// time on).
template <class Visit>
void traverse_ray_3d_indexed(const GridGeometry& g, double x, double y, double z, double dx, double dy, double dz,
                             double length, Visit&& visit) {
  const double gx = g.to_grid_x(x), gy = g.to_grid_y(y), gz = g.to_grid_z(z);
  const double max_t = length / g.resolution;
  int c[3] = {static_cast<int>(std::floor(gx)), static_cast<int>(std::floor(gy)), static_cast<int>(std::floor(gz))};
  if (!g.contains(c[0], c[1], c[2])) return;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double o[3] = {gx, gy, gz}, d[3] = {dx, dy, dz};
  const int size[3] = {g.width, g.height, g.depth};
  const std::uint32_t stride[3] = {1u, static_cast<std::uint32_t>(g.width),
                                   static_cast<std::uint32_t>(g.width) * static_cast<std::uint32_t>(g.height)};
  std::uint32_t step[3];  // index steps, modulo 2^32
  int left[3];            // steps along each axis before the ray leaves the grid
  int direction[3];
  double delta[3], next[3];
  for (int k = 0; k < 3; ++k) {
    step[k] = d[k] > 0 ? stride[k] : 0u - stride[k];
    left[k] = d[k] > 0 ? size[k] - 1 - c[k] : c[k];
    direction[k] = 2 * k + (d[k] > 0 ? 0 : 1);
    delta[k] = d[k] != 0 ? std::abs(1.0 / d[k]) : kInf;
    next[k] = d[k] != 0 ? (d[k] > 0 ? (c[k] + 1 - o[k]) : (o[k] - c[k])) * delta[k] : kInf;
  }
  // Each axis's state in scalars, not in arrays indexed by the axis: an indexed array lives in memory,
  // and its loads and stores would chain every step to the one before.
  double next0 = next[0], next1 = next[1], next2 = next[2];
  const double delta0 = delta[0], delta1 = delta[1], delta2 = delta[2];
  int left0 = left[0], left1 = left[1], left2 = left[2];
  std::uint32_t index = g.index(c[0], c[1], c[2]);
  double t = 0.0;
  int entered = -1;
  for (;;) {
    if constexpr (std::is_invocable_v<Visit, std::uint32_t, double, int>) {
      if (!visit(index, t * g.resolution, entered)) return;
    } else {
      if (!visit(index, t * g.resolution)) return;
    }
    // The axis traverse_ray_3d steps along, ties included: 0 if next0 < next1 and next0 < next2, else
    // 1 if next1 < next2 (and not next0 < next1), else 2.
    if (next0 < next1 && next0 < next2) {
      t = next0, next0 += delta0;
      if (t >= max_t || left0-- == 0) return;
      index += step[0], entered = direction[0];
    } else if (!(next0 < next1) && next1 < next2) {
      t = next1, next1 += delta1;
      if (t >= max_t || left1-- == 0) return;
      index += step[1], entered = direction[1];
    } else {
      t = next2, next2 += delta2;
      if (t >= max_t || left2-- == 0) return;
      index += step[2], entered = direction[2];
    }
  }
}

/// traverse_ray_3d_indexed's voxels as coordinates: `visit(cx, cy, cz, t)`, the same voxels, entry
/// distances and stops.
template <class Visit>
void traverse_ray_3d(const GridGeometry& g, double x, double y, double z, double dx, double dy, double dz,
                     double length, Visit&& visit) {
  int c[3] = {static_cast<int>(std::floor(g.to_grid_x(x))), static_cast<int>(std::floor(g.to_grid_y(y))),
              static_cast<int>(std::floor(g.to_grid_z(z)))};
  traverse_ray_3d_indexed(g, x, y, z, dx, dy, dz, length, [&](std::uint32_t, double t, int face) {
    if (face >= 0) c[face / 2] += face % 2 ? -1 : 1;
    return visit(c[0], c[1], c[2], t);
  });
}

}  // namespace explore
