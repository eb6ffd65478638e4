#include "explore/world/generators/raster2d.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

namespace explore::raster2d {

void fill_convex(World& w, const std::vector<Vec2>& poly) {
  const auto& g = w.geometry;
  double minx = 1e300, maxx = -1e300, miny = 1e300, maxy = -1e300;
  for (auto p : poly) {
    minx = std::min(minx, p.x), maxx = std::max(maxx, p.x);
    miny = std::min(miny, p.y), maxy = std::max(maxy, p.y);
  }
  const int x0 = std::max(0, static_cast<int>(std::floor(g.to_grid_x(minx))));
  const int x1 = std::min(g.width - 1, static_cast<int>(std::floor(g.to_grid_x(maxx))));
  const int y0 = std::max(0, static_cast<int>(std::floor(g.to_grid_y(miny))));
  const int y1 = std::min(g.height - 1, static_cast<int>(std::floor(g.to_grid_y(maxy))));
  const std::size_t n = poly.size();
  for (int cy = y0; cy <= y1; ++cy)
    for (int cx = x0; cx <= x1; ++cx) {
      const double px = g.cell_center_x(cx), py = g.cell_center_y(cy);
      bool pos = false, neg = false;
      for (std::size_t i = 0; i < n; ++i) {
        const Vec2 a = poly[i], b = poly[(i + 1) % n];
        const double cross = (b.x - a.x) * (py - a.y) - (b.y - a.y) * (px - a.x);
        pos |= cross > 0;
        neg |= cross < 0;
      }
      if (!(pos && neg)) w.cells[g.index(cx, cy)] = CellState::Occupied;
    }
}

void draw_segment(World& w, Vec2 a, Vec2 b, double half_width) {
  const auto& g = w.geometry;
  const int x0 = std::max(0, static_cast<int>(std::floor(g.to_grid_x(std::min(a.x, b.x) - half_width))));
  const int x1 = std::min(g.width - 1, static_cast<int>(std::floor(g.to_grid_x(std::max(a.x, b.x) + half_width))));
  const int y0 = std::max(0, static_cast<int>(std::floor(g.to_grid_y(std::min(a.y, b.y) - half_width))));
  const int y1 = std::min(g.height - 1, static_cast<int>(std::floor(g.to_grid_y(std::max(a.y, b.y) + half_width))));
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  for (int cy = y0; cy <= y1; ++cy)
    for (int cx = x0; cx <= x1; ++cx) {
      const double px = g.cell_center_x(cx), py = g.cell_center_y(cy);
      double t = len2 > 0 ? ((px - a.x) * dx + (py - a.y) * dy) / len2 : 0.0;
      t = std::clamp(t, 0.0, 1.0);
      const double ex = a.x + t * dx - px, ey = a.y + t * dy - py;
      if (ex * ex + ey * ey <= half_width * half_width) w.cells[g.index(cx, cy)] = CellState::Occupied;
    }
}

void fill_disk(World& w, Vec2 c, double r) {
  const auto& g = w.geometry;
  const int x0 = std::max(0, static_cast<int>(std::floor(g.to_grid_x(c.x - r))));
  const int x1 = std::min(g.width - 1, static_cast<int>(std::floor(g.to_grid_x(c.x + r))));
  const int y0 = std::max(0, static_cast<int>(std::floor(g.to_grid_y(c.y - r))));
  const int y1 = std::min(g.height - 1, static_cast<int>(std::floor(g.to_grid_y(c.y + r))));
  for (int cy = y0; cy <= y1; ++cy)
    for (int cx = x0; cx <= x1; ++cx) {
      const double dx = g.cell_center_x(cx) - c.x, dy = g.cell_center_y(cy) - c.y;
      if (dx * dx + dy * dy <= r * r) w.cells[g.index(cx, cy)] = CellState::Occupied;
    }
}

namespace {

/// Calls fn(cell) for every cell whose centre lies in [x0, x1] × [y0, y1] (metres).
template <typename F>
void for_each_in_box(World& w, double x0, double y0, double x1, double y1, F&& fn) {
  const auto& g = w.geometry;
  // Cell c's centre is at (c + 0.5) · resolution from the origin: the first centre >= x0 and the last <= x1.
  const int cx0 = std::max(0, static_cast<int>(std::ceil(g.to_grid_x(x0) - 0.5)));
  const int cx1 = std::min(g.width - 1, static_cast<int>(std::floor(g.to_grid_x(x1) - 0.5)));
  const int cy0 = std::max(0, static_cast<int>(std::ceil(g.to_grid_y(y0) - 0.5)));
  const int cy1 = std::min(g.height - 1, static_cast<int>(std::floor(g.to_grid_y(y1) - 0.5)));
  for (int cy = cy0; cy <= cy1; ++cy)
    for (int cx = cx0; cx <= cx1; ++cx) fn(w.cells[g.index(cx, cy)]);
}

}  // namespace

void fill_box(World& w, double x0, double y0, double x1, double y1, CellState state) {
  for_each_in_box(w, x0, y0, x1, y1, [state](CellState& c) { c = state; });
}

void replace_in_box(World& w, double x0, double y0, double x1, double y1, CellState from, CellState to) {
  for_each_in_box(w, x0, y0, x1, y1, [from, to](CellState& c) {
    if (c == from) c = to;
  });
}

std::vector<Vec2> rectangle(Vec2 centre, double sx, double sy, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  std::vector<Vec2> out;
  for (auto [u, v] : std::array<std::array<double, 2>, 4>{{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}}) {
    const double lx = u * sx / 2, ly = v * sy / 2;
    out.push_back({centre.x + c * lx - s * ly, centre.y + s * lx + c * ly});
  }
  return out;
}

double shorter_side(const GridGeometry& g) { return std::min(g.width, g.height) * g.resolution; }

}  // namespace explore::raster2d
