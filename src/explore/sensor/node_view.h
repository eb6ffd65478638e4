#pragma once
// The per-node ray geometry and true measurement that stay fixed for a (world, node set) pair. Every
// sensor (2D laser, depth camera, recorded depth frames) produces one; belief updates, information
// gain and coverage read only this, so they are the same code in 2D and 3D.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "explore/sensor/ray_cells.h"

namespace explore {

/// The cells each ray passes through (up to maximum range, the grid border or the first Outside cell,
/// ignoring obstacles, so the belief-side metrics can walk past unknown obstacles), and the true
/// measurement of the world.
struct NodeView {
  RayCells cells;  ///< every ray's cells; positions (below) count them over all rays together
  /// Position of the first occupied cell of each ray, or ray_end(r) when the ray ends without a hit
  /// (max range, border, outside region). Cells before it were seen free.
  std::vector<std::uint32_t> ray_hit;
  /// Empty, or per ray the end of the run of cells seen free when it differs from ray_hit: a real depth
  /// pixel without a return (ray_free_end = ray_begin) tells nothing about the cells along it.
  std::vector<std::uint32_t> ray_free_end;
  std::vector<std::uint32_t> hit_cells;  ///< unique cells measured occupied (the rays' end points), ascending

  std::size_t ray_count() const { return ray_hit.size(); }
  std::uint32_t ray_begin(std::size_t r) const { return cells.begin(r); }
  std::uint32_t ray_end(std::size_t r) const { return cells.end(r); }
  bool ray_has_hit(std::size_t r) const { return ray_hit[r] < ray_end(r); }
  std::uint32_t free_end(std::size_t r) const { return ray_free_end.empty() ? ray_hit[r] : ray_free_end[r]; }

  /// Ray by ray: on_free(cell) for each cell the ray saw free, then on_hit(cell) for its hit cell, if any.
  template <class Free, class Hit>
  void for_each_measured(Free&& on_free, Hit&& on_hit) const {
    cells.visit([&](const auto& rays) {
      for (std::size_t r = 0; r < ray_count(); ++r) {
        std::uint32_t c = rays.first(r), i = ray_begin(r);
        for (; i < free_end(r); c = rays.next(c, ++i)) on_free(c);
        if (!ray_has_hit(r)) continue;
        while (i < ray_hit[r]) c = rays.next(c, ++i);
        on_hit(c);
      }
    });
  }

  /// Fills hit_cells from the rays.
  void collect_hit_cells();

  /// The unique cells this node measures: free (passed, not hit) and hit (a cell both passed and hit
  /// counts as hit), ascending. `cell_count` is the grid's size: one linear pass over marks replaces
  /// sorting the cells. Computed when asked (only per-scan belief updates need the free cells), as they
  /// would take a fifth of a 3D view's memory.
  struct MeasuredCells {
    std::vector<std::uint32_t> free, hit;
  };
  MeasuredCells measured_cells(std::size_t cell_count) const;

  /// Bytes held on the heap.
  std::size_t heap_bytes() const;
};

}  // namespace explore
