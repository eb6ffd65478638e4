#pragma once
// Ground-truth 2D world: a dense occupancy grid in metric coordinates.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace explore {

/// What a ground-truth cell holds. `Outside` marks cells that are not part of the world (the unknown
/// region of a SLAM map): no nodes are placed there, rays stop there, and they are not objects.
enum class CellState : std::uint8_t { Free = 0, Occupied = 1, Outside = 2 };

/// Placement of a grid in the plane. Cell (cx, cy) covers
/// [origin_x + cx·resolution, origin_x + (cx+1)·resolution) × [origin_y + cy·resolution, ...).
/// Row cy = 0 is the bottom (smallest y), as in ROS maps after flipping the image.
struct GridGeometry {
  int width = 0;            ///< cells along x
  int height = 0;           ///< cells along y
  double resolution = 1.0;  ///< metres per cell
  double origin_x = 0.0;    ///< metric x of the lower-left corner of cell (0, 0)
  double origin_y = 0.0;

  std::size_t size() const { return static_cast<std::size_t>(width) * static_cast<std::size_t>(height); }
  bool contains(int cx, int cy) const { return cx >= 0 && cy >= 0 && cx < width && cy < height; }
  std::uint32_t index(int cx, int cy) const {
    return static_cast<std::uint32_t>(cy) * static_cast<std::uint32_t>(width) + static_cast<std::uint32_t>(cx);
  }
  /// Continuous grid coordinate (in cells) of a metric coordinate.
  double to_grid_x(double x) const { return (x - origin_x) / resolution; }
  double to_grid_y(double y) const { return (y - origin_y) / resolution; }
  double cell_center_x(int cx) const { return origin_x + (cx + 0.5) * resolution; }
  double cell_center_y(int cy) const { return origin_y + (cy + 0.5) * resolution; }
  /// Cell containing a metric point; false if outside the grid.
  bool cell_of(double x, double y, int& cx, int& cy) const {
    const double gx = std::floor(to_grid_x(x)), gy = std::floor(to_grid_y(y));
    if (gx < 0 || gy < 0 || gx >= width || gy >= height) return false;
    cx = static_cast<int>(gx);
    cy = static_cast<int>(gy);
    return true;
  }
  double extent_x() const { return width * resolution; }
  double extent_y() const { return height * resolution; }
};

struct World2D {
  GridGeometry geometry;
  std::vector<CellState> cells;  ///< row-major, size geometry.size()
  std::string source;            ///< human-readable origin ("parallel_lines seed 17", a file path)

  CellState at(int cx, int cy) const { return cells[geometry.index(cx, cy)]; }
  std::size_t count(CellState state) const;
  /// Throws InputError (naming `source`) if the world has no object or no free cell.
  void validate() const;
};

}  // namespace explore
