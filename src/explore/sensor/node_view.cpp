#include "explore/sensor/node_view.h"

#include <algorithm>

namespace explore {

void NodeView::collect_measured_cells(std::size_t cell_count) {
  free_cells.clear();
  hit_cells.clear();
  // Marks per cell (1 = seen free, 2 = hit), reused across calls on this thread and cleared as read.
  thread_local std::vector<std::uint8_t> mark;
  if (mark.size() < cell_count) mark.assign(cell_count, 0);
  std::uint32_t lo = UINT32_MAX, hi = 0;
  for (std::size_t r = 0; r < ray_count(); ++r) {
    for (std::uint32_t i = ray_begin[r]; i < free_end(r); ++i) {
      const std::uint32_t c = cells[i];
      mark[c] |= 1;
      lo = std::min(lo, c), hi = std::max(hi, c);
    }
    if (ray_has_hit(r)) {
      const std::uint32_t c = cells[ray_hit[r]];
      mark[c] |= 2;  // occupied wins, as in OctoMap's insertPointCloud
      lo = std::min(lo, c), hi = std::max(hi, c);
    }
  }
  if (lo > hi) return;
  for (std::uint32_t c = lo; c <= hi; ++c) {
    if (!mark[c]) continue;
    (mark[c] & 2 ? hit_cells : free_cells).push_back(c);
    mark[c] = 0;
  }
}

}  // namespace explore
