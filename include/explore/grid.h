#pragma once
// Ground-truth world: a dense occupancy grid in metric coordinates, a plane of cells in 2D or a block
// of voxels in 3D. Everything downstream (belief, gain, coverage) addresses cells by their index only,
// so it is the same code in both; only the sensor, node sampling and pictures look at the dimension.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "explore/geometry.h"

namespace explore {

/// What a ground-truth cell holds. `Outside` marks cells that are not part of the world (the unknown
/// region of a SLAM map): no nodes are placed there, rays stop there, and they are not objects.
enum class CellState : std::uint8_t { Free = 0, Occupied = 1, Outside = 2 };

/// Placement of a grid in space. Cell (cx, cy, cz) covers
/// [origin_x + cx·resolution, origin_x + (cx+1)·resolution) × [origin_y + cy·resolution, ...) × [...z...).
/// Row cy = 0 is the bottom (smallest y), as in ROS maps after flipping the image; layer cz = 0 is the
/// lowest (z is up). A 2D grid has dims = 2 and depth = 1.
struct GridGeometry {
  int width = 0;            ///< cells along x
  int height = 0;           ///< cells along y
  int depth = 1;            ///< cells along z (1 in 2D)
  double resolution = 1.0;  ///< metres per cell (cubic voxels in 3D)
  double origin_x = 0.0;    ///< metric x of the lower-left corner of cell (0, 0, 0)
  double origin_y = 0.0;
  double origin_z = 0.0;
  int dims = 2;  ///< 2: a plane of cells seen by a laser; 3: voxels seen by a depth camera

  bool volumetric() const { return dims == 3; }
  /// Same size, resolution, origin and dimension: cell i means the same place in both grids.
  bool same_placement(const GridGeometry& o) const {
    return width == o.width && height == o.height && depth == o.depth && resolution == o.resolution &&
           origin_x == o.origin_x && origin_y == o.origin_y && origin_z == o.origin_z && dims == o.dims;
  }
  std::size_t size() const {
    return static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * static_cast<std::size_t>(depth);
  }
  bool contains(int cx, int cy) const { return cx >= 0 && cy >= 0 && cx < width && cy < height; }
  bool contains(int cx, int cy, int cz) const { return contains(cx, cy) && cz >= 0 && cz < depth; }
  std::uint32_t index(int cx, int cy, int cz = 0) const {
    return (static_cast<std::uint32_t>(cz) * static_cast<std::uint32_t>(height) + static_cast<std::uint32_t>(cy)) *
               static_cast<std::uint32_t>(width) +
           static_cast<std::uint32_t>(cx);
  }
  /// Inverse of index().
  void coords(std::uint32_t idx, int& cx, int& cy, int& cz) const {
    cx = static_cast<int>(idx % static_cast<std::uint32_t>(width));
    const std::uint32_t rest = idx / static_cast<std::uint32_t>(width);
    cy = static_cast<int>(rest % static_cast<std::uint32_t>(height));
    cz = static_cast<int>(rest / static_cast<std::uint32_t>(height));
  }
  /// Continuous grid coordinate (in cells) of a metric coordinate.
  double to_grid_x(double x) const { return (x - origin_x) / resolution; }
  double to_grid_y(double y) const { return (y - origin_y) / resolution; }
  double cell_center_x(int cx) const { return origin_x + (cx + 0.5) * resolution; }
  double to_grid_z(double z) const { return (z - origin_z) / resolution; }
  double cell_center_y(int cy) const { return origin_y + (cy + 0.5) * resolution; }
  double cell_center_z(int cz) const { return origin_z + (cz + 0.5) * resolution; }
  /// Cell containing a metric point; false if outside the grid.
  bool cell_of(double x, double y, int& cx, int& cy) const {
    const double gx = std::floor(to_grid_x(x)), gy = std::floor(to_grid_y(y));
    if (gx < 0 || gy < 0 || gx >= width || gy >= height) return false;
    cx = static_cast<int>(gx);
    cy = static_cast<int>(gy);
    return true;
  }
  /// Voxel containing a metric point; false if outside the grid.
  bool cell_of(double x, double y, double z, int& cx, int& cy, int& cz) const {
    const double gz = std::floor(to_grid_z(z));
    if (gz < 0 || gz >= depth || !cell_of(x, y, cx, cy)) return false;
    cz = static_cast<int>(gz);
    return true;
  }
  double extent_x() const { return width * resolution; }
  double extent_y() const { return height * resolution; }
  double extent_z() const { return volumetric() ? depth * resolution : 0.0; }
  /// Length of the grid's diagonal (metres): the scale of distances in this world.
  double diagonal() const {
    if (!volumetric()) return std::hypot(extent_x(), extent_y());  // bit-identical to the 2D features
    return std::sqrt(extent_x() * extent_x() + extent_y() * extent_y() + extent_z() * extent_z());
  }
};

struct RecordedSequence;

struct World {
  GridGeometry geometry;
  std::vector<CellState> cells;  ///< x fastest, then y, then z; size geometry.size()
  std::string source;            ///< human-readable origin ("parallel_lines seed 17", a file path)
  /// Worlds built from a real recording (TUM RGB-D): the pose of each recorded frame. Nodes are then
  /// recorded frames (Pose::frame = f) and their measurements the recorded depth images in
  /// `recording` (sensor/recording.h), not ray casts. Both empty for other worlds.
  std::vector<Pose> frame_poses;
  std::shared_ptr<const RecordedSequence> recording;
  bool recorded() const { return recording != nullptr; }

  CellState at(int cx, int cy, int cz = 0) const { return cells[geometry.index(cx, cy, cz)]; }
  std::size_t count(CellState state) const;
  /// Throws InputError (naming `source`) if the world has no object or no free cell.
  void validate() const;
};

}  // namespace explore
