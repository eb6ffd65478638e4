#include "explore/sensor/node_view.h"

#include <algorithm>

namespace explore {

void NodeView::collect_hit_cells() {
  hit_cells.clear();
  for_each_measured([](std::uint32_t) {}, [&](std::uint32_t c) { hit_cells.push_back(c); });
  std::sort(hit_cells.begin(), hit_cells.end());
  hit_cells.erase(std::unique(hit_cells.begin(), hit_cells.end()), hit_cells.end());
  hit_cells.shrink_to_fit();
}

NodeView::MeasuredCells NodeView::measured_cells(std::size_t cell_count) const {
  MeasuredCells out;
  // Marks per cell (1 = seen free, 2 = hit), reused across calls on this thread and cleared as read.
  thread_local std::vector<std::uint8_t> mark;
  if (mark.size() < cell_count) mark.assign(cell_count, 0);
  // A plain pointer: through the vector, every byte store could alias its data pointer, which is then
  // reloaded from thread-local storage each time (__tls_get_addr in PIC code).
  std::uint8_t* const m = mark.data();
  std::uint32_t lo = UINT32_MAX, hi = 0;
  auto mark_cell = [&](std::uint32_t c, std::uint8_t bit) {
    m[c] |= bit;
    lo = std::min(lo, c), hi = std::max(hi, c);
  };
  // Occupied wins, as in OctoMap's insertPointCloud.
  for_each_measured([&](std::uint32_t c) { mark_cell(c, 1); }, [&](std::uint32_t c) { mark_cell(c, 2); });
  if (lo > hi) return out;
  for (std::uint32_t c = lo; c <= hi; ++c) {
    if (!m[c]) continue;
    (m[c] & 2 ? out.hit : out.free).push_back(c);
    m[c] = 0;
  }
  return out;
}

std::size_t NodeView::heap_bytes() const {
  return cells.heap_bytes() +
         (ray_hit.capacity() + ray_free_end.capacity() + hit_cells.capacity()) * sizeof(std::uint32_t);
}

}  // namespace explore
