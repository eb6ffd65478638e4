#pragma once
// Drawing shapes into a 2D grid, for the 2D generators: a cell is an object when its centre is inside.
#include <vector>

#include "explore/grid.h"

namespace explore::raster2d {

struct Vec2 {
  double x, y;
};

/// Marks every cell whose centre lies in the convex polygon (vertices in metric coordinates, any order
/// around the boundary).
void fill_convex(World& w, const std::vector<Vec2>& poly);
/// Marks every cell whose centre is within `half_width` of segment ab.
void draw_segment(World& w, Vec2 a, Vec2 b, double half_width);
/// Marks every cell whose centre is within `radius` of `centre`.
void fill_disk(World& w, Vec2 centre, double radius);
/// Sets every cell whose centre lies in the axis-aligned box [x0, x1] × [y0, y1] (metres) to `state`.
void fill_box(World& w, double x0, double y0, double x1, double y1, CellState state);
/// The same box: only its cells that hold `from` are set to `to`.
void replace_in_box(World& w, double x0, double y0, double x1, double y1, CellState from, CellState to);
/// The corners of an sx × sy rectangle around `centre`, turned by `angle` radians.
std::vector<Vec2> rectangle(Vec2 centre, double sx, double sy, double angle);
/// The map's shorter side in metres: the unit of the generators' "_frac" lengths.
double shorter_side(const GridGeometry& g);

}  // namespace explore::raster2d
