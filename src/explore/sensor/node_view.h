#pragma once
// The per-node ray geometry and true measurement that stay fixed for a (world, node set) pair. Every
// sensor (2D laser, depth camera, recorded depth frames) produces one; belief updates, information
// gain and coverage read only this, so they are the same code in 2D and 3D.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace explore {

/// The cells each ray passes through (up to maximum range, the grid border or the first Outside cell,
/// ignoring obstacles, so the belief-side metrics can walk past unknown obstacles), and the true
/// measurement of the world.
struct NodeView {
  std::vector<std::uint32_t> cells;      ///< all rays' cells, concatenated (cell indices)
  std::vector<std::uint32_t> ray_begin;  ///< ray r has cells [ray_begin[r], ray_begin[r+1])
  /// Position (absolute, into `cells`) of the first occupied cell of each ray, or ray_begin[r+1] when the
  /// ray ends without a hit (max range, border, outside region). Cells before it were seen free.
  std::vector<std::uint32_t> ray_hit;
  /// Empty, or per ray the end of the run of cells seen free when it differs from ray_hit: a real depth
  /// pixel without a return (ray_free_end = ray_begin) tells nothing about the cells along it.
  std::vector<std::uint32_t> ray_free_end;
  std::vector<std::uint32_t> free_cells;  ///< unique cells measured free by this node (hit cells excluded)
  std::vector<std::uint32_t> hit_cells;   ///< unique cells measured occupied (the rays' end points)

  std::size_t ray_count() const { return ray_hit.size(); }
  bool ray_has_hit(std::size_t r) const { return ray_hit[r] < ray_begin[r + 1]; }
  std::uint32_t free_end(std::size_t r) const { return ray_free_end.empty() ? ray_hit[r] : ray_free_end[r]; }

  /// Fills free_cells and hit_cells (sorted, unique; a cell both passed and hit counts as hit) from the
  /// rays. `cell_count` is the grid's size: one linear pass over marks replaces sorting the cells.
  void collect_measured_cells(std::size_t cell_count);
};

}  // namespace explore
