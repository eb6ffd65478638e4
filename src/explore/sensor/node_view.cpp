#include "explore/sensor/node_view.h"

#include <algorithm>

namespace explore {

void NodeView::collect_measured_cells(std::size_t cell_count) {
  free_cells.clear();
  hit_cells.clear();
  // Marks per cell (1 = seen free, 2 = hit), reused across calls on this thread and cleared as read.
  thread_local std::vector<std::uint8_t> mark;
  if (mark.size() < cell_count) mark.assign(cell_count, 0);
  // A plain pointer: through the vector, every byte store could alias its data pointer, which is then
  // reloaded from thread-local storage each time (__tls_get_addr in PIC code: a fifth of building the
  // online planner's views).
  std::uint8_t* const m = mark.data();
  std::uint32_t lo = UINT32_MAX, hi = 0;
  for (std::size_t r = 0; r < ray_count(); ++r) {
    for (std::uint32_t i = ray_begin[r]; i < free_end(r); ++i) {
      const std::uint32_t c = cells[i];
      m[c] |= 1;
      lo = std::min(lo, c), hi = std::max(hi, c);
    }
    if (ray_has_hit(r)) {
      const std::uint32_t c = cells[ray_hit[r]];
      m[c] |= 2;  // occupied wins, as in OctoMap's insertPointCloud
      lo = std::min(lo, c), hi = std::max(hi, c);
    }
  }
  if (lo > hi) return;
  for (std::uint32_t c = lo; c <= hi; ++c) {
    if (!m[c]) continue;
    (m[c] & 2 ? hit_cells : free_cells).push_back(c);
    m[c] = 0;
  }
}

}  // namespace explore
