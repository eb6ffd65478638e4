#include "explore/sensor/node_view.h"

#include <algorithm>

namespace explore {

void NodeView::collect_measured_cells() {
  free_cells.clear();
  hit_cells.clear();
  for (std::size_t r = 0; r < ray_count(); ++r) {
    for (std::uint32_t i = ray_begin[r]; i < free_end(r); ++i) free_cells.push_back(cells[i]);
    if (ray_has_hit(r)) hit_cells.push_back(cells[ray_hit[r]]);
  }
  auto unique_sorted = [](std::vector<std::uint32_t>& xs) {
    std::sort(xs.begin(), xs.end());
    xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  };
  unique_sorted(free_cells);
  unique_sorted(hit_cells);
  // A cell that one ray passed and another hit counts as hit (OctoMap's insertPointCloud rule).
  std::vector<std::uint32_t> only_free;
  std::set_difference(free_cells.begin(), free_cells.end(), hit_cells.begin(), hit_cells.end(),
                      std::back_inserter(only_free));
  free_cells.swap(only_free);
}

}  // namespace explore
