#include "explore/grid.h"

#include <algorithm>

#include "explore/error.h"

namespace explore {

std::size_t World::count(CellState state) const {
  return static_cast<std::size_t>(std::count(cells.begin(), cells.end(), state));
}

void World::validate() const {
  if (cells.size() != geometry.size() || geometry.size() == 0)
    throw InputError(source + ": world grid is empty or inconsistent");
  if (count(CellState::Occupied) == 0)
    throw InputError(source + ": world has no object (occupied) cells, so coverage is undefined");
  if (count(CellState::Free) == 0) throw InputError(source + ": world has no free cells to place nodes in");
}

}  // namespace explore
