#include "explore/sensor/node_view.h"

#include <algorithm>

namespace explore {

void NodeView::collect_hit_cells() {
  hit_cells.clear();
  cells.visit([&](const auto& rays) {
    for (std::size_t r = 0; r < ray_count(); ++r) {
      if (!ray_has_hit(r)) continue;
      std::uint32_t c = rays.first(r);
      for (std::uint32_t i = ray_begin(r); i < ray_hit[r];) c = rays.next(c, ++i);
      hit_cells.push_back(c);
    }
  });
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
  cells.visit([&](const auto& rays) {
    for (std::size_t r = 0; r < ray_count(); ++r) {
      std::uint32_t c = rays.first(r), i = ray_begin(r);
      for (; i < free_end(r); c = rays.next(c, ++i)) {
        m[c] |= 1;
        lo = std::min(lo, c), hi = std::max(hi, c);
      }
      if (!ray_has_hit(r)) continue;
      while (i < ray_hit[r]) c = rays.next(c, ++i);
      m[c] |= 2;  // occupied wins, as in OctoMap's insertPointCloud
      lo = std::min(lo, c), hi = std::max(hi, c);
    }
  });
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
