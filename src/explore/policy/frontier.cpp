#include "explore/policy/frontier.h"

#include <cmath>
#include <cstdlib>
#include <deque>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

#include <nlohmann/json.hpp>

#include "explore/error.h"

namespace explore {

void validate(const FrontierSettings& s, const std::string& prefix) {
  auto finite_nonnegative = [&](double v, const char* name) {
    if (!(v >= 0) || std::isinf(v)) throw InputError(prefix + name + " must be a finite number >= 0");
  };
  finite_nonnegative(s.potential_scale, "potential_scale");
  finite_nonnegative(s.gain_scale, "gain_scale");
  finite_nonnegative(s.min_size, "min_size");
}

FrontierCell frontier_class(const EvidenceGrid& belief, std::uint32_t cell) {
  if (!belief.measured(cell)) return FrontierCell::Unknown;
  return belief.probability(cell) < static_cast<float>(belief.config().prior) ? FrontierCell::Free
                                                                              : FrontierCell::Occupied;
}

namespace {

constexpr std::int32_t kNone = -1;

/// The neighbours of a cell inside the grid: the faces only (4 in 2D, 6 in 3D) or every cell around it
/// (8 or 26), with the step's length in cells.
template <class F>
void for_each_neighbour(const GridGeometry& g, std::uint32_t cell, bool faces_only, F&& f) {
  static constexpr double kStep[4] = {0, 1, 1.4142135623730951, 1.7320508075688772};
  int x, y, z;
  g.coords(cell, x, y, z);
  const int dz = g.volumetric() ? 1 : 0;
  for (int oz = -dz; oz <= dz; ++oz)
    for (int oy = -1; oy <= 1; ++oy)
      for (int ox = -1; ox <= 1; ++ox) {
        const int n = std::abs(ox) + std::abs(oy) + std::abs(oz);
        if (n == 0 || (faces_only && n > 1) || !g.contains(x + ox, y + oy, z + oz)) continue;
        f(g.index(x + ox, y + oy, z + oz), ox, oy, oz, kStep[n]);
      }
}

double centre_distance(const GridGeometry& g, std::uint32_t cell, const Pose& p) {
  int x, y, z;
  g.coords(cell, x, y, z);
  const double dx = g.cell_center_x(x) - p.x, dy = g.cell_center_y(y) - p.y;
  const double dz = g.volumetric() ? g.cell_center_z(z) - p.z : 0.0;
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

bool robot_cell(const GridGeometry& g, const Pose& p, std::uint32_t& cell) {
  int x, y, z = 0;
  if (g.volumetric() ? !g.cell_of(p.x, p.y, p.z, x, y, z) : !g.cell_of(p.x, p.y, x, y)) return false;
  cell = g.index(x, y, z);
  return true;
}

/// The frontiers of one belief, grown on demand from the unknown cells a search of free space meets.
class FrontierSearch {
 public:
  FrontierSearch(const EvidenceGrid& belief, const Pose& robot, double min_size)
      : belief_(belief),
        g_(belief.geometry()),
        robot_(robot),
        min_cells_(min_size / g_.resolution),
        frontier_of_(g_.size(), kNone),
        free_side_(g_.size(), 0) {}

  FrontierCell cls(std::uint32_t c) const { return frontier_class(belief_, c); }

  /// The robot's cell if free, else the free cell nearest it (face steps through any cell); false when
  /// the robot is outside the grid or no cell is known free.
  bool start(std::uint32_t& out) const {
    std::uint32_t c;
    if (!robot_cell(g_, robot_, c)) return false;
    std::vector<std::uint8_t> seen(g_.size(), 0);
    std::deque<std::uint32_t> queue{c};
    seen[c] = 1;
    while (!queue.empty()) {
      const std::uint32_t cur = queue.front();
      queue.pop_front();
      if (cls(cur) == FrontierCell::Free) return out = cur, true;
      for_each_neighbour(g_, cur, true, [&](std::uint32_t n, int, int, int, double) {
        if (!seen[n]) seen[n] = 1, queue.push_back(n);
      });
    }
    return false;
  }

  /// A frontier cell: unknown with a free face neighbour.
  bool is_frontier_cell(std::uint32_t c) const {
    if (cls(c) != FrontierCell::Unknown) return false;
    bool free_beside = false;
    for_each_neighbour(g_, c, true, [&](std::uint32_t n, int, int, int, double) {
      free_beside = free_beside || cls(n) == FrontierCell::Free;
    });
    return free_beside;
  }

  /// The index of the frontier that unknown cell `seed` belongs to (growing it if it is new), or kNone
  /// when `seed` is no frontier cell.
  std::int32_t frontier_at(std::uint32_t seed) {
    if (frontier_of_[seed] != kNone) return frontier_of_[seed];
    if (!is_frontier_cell(seed)) return kNone;
    const auto id = static_cast<std::int32_t>(frontiers_.size());
    Frontier f;
    f.min_distance = std::numeric_limits<double>::infinity();
    std::deque<std::uint32_t> queue{seed};
    frontier_of_[seed] = id;
    while (!queue.empty()) {
      const std::uint32_t c = queue.front();
      queue.pop_front();
      f.cells.push_back(c);
      int x, y, z;
      g_.coords(c, x, y, z);
      f.centroid[0] += g_.cell_center_x(x);
      f.centroid[1] += g_.cell_center_y(y);
      f.centroid[2] += g_.volumetric() ? g_.cell_center_z(z) : 0.0;
      const double d = centre_distance(g_, c, robot_);
      if (d < f.min_distance) {
        f.min_distance = d;
        f.closest[0] = g_.cell_center_x(x);
        f.closest[1] = g_.cell_center_y(y);
        f.closest[2] = g_.volumetric() ? g_.cell_center_z(z) : 0.0;
      }
      for_each_neighbour(g_, c, true, [&](std::uint32_t n, int, int, int, double) {
        if (cls(n) == FrontierCell::Free && !free_side_[n]) free_side_[n] = 1, f.free_side.push_back(n);
      });
      for_each_neighbour(g_, c, false, [&](std::uint32_t n, int, int, int, double) {
        if (frontier_of_[n] == kNone && is_frontier_cell(n)) frontier_of_[n] = id, queue.push_back(n);
      });
    }
    for (double& v : f.centroid) v /= static_cast<double>(f.cells.size());
    frontiers_.push_back(std::move(f));
    return id;
  }

  bool large_enough(std::int32_t id) const {
    return static_cast<double>(frontiers_[static_cast<std::size_t>(id)].cells.size()) >= min_cells_ - 1e-9;
  }

  /// explore_lite's breadth-first search over free cells: every frontier met, large enough or not.
  void search_all(std::uint32_t start, std::vector<std::int32_t>& met) {
    std::vector<std::uint8_t> seen(g_.size(), 0);
    std::deque<std::uint32_t> queue{start};
    seen[start] = 1;
    while (!queue.empty()) {
      const std::uint32_t c = queue.front();
      queue.pop_front();
      for_each_neighbour(g_, c, true, [&](std::uint32_t n, int, int, int, double) {
        if (seen[n]) return;
        const FrontierCell k = cls(n);
        if (k == FrontierCell::Free) {
          seen[n] = 1;
          queue.push_back(n);
        } else if (k == FrontierCell::Unknown && frontier_of_[n] == kNone) {
          const std::int32_t id = frontier_at(n);
          if (id != kNone) met.push_back(id);
        }
      });
    }
  }

  /// A step between free cells that cuts no corner: every cell of the unit box it crosses is free.
  bool clear_step(std::uint32_t from, int ox, int oy, int oz) const {
    int x, y, z;
    g_.coords(from, x, y, z);
    for (int sz = 0; sz <= std::abs(oz); ++sz)
      for (int sy = 0; sy <= std::abs(oy); ++sy)
        for (int sx = 0; sx <= std::abs(ox); ++sx) {
          if (sx + sy + sz == 0) continue;
          const std::uint32_t c = g_.index(x + sx * ox, y + sy * oy, z + sz * oz);
          if (cls(c) != FrontierCell::Free) return false;
        }
    return true;
  }

  /// Dijkstra over free cells (8 or 26 neighbours) until a free cell beside a large enough frontier is
  /// settled.
  bool nearest(std::uint32_t start, std::uint32_t& cell, double& distance) {
    using Entry = std::pair<double, std::uint32_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
    std::vector<double> dist(g_.size(), std::numeric_limits<double>::infinity());
    dist[start] = centre_distance(g_, start, robot_);
    heap.push({dist[start], start});
    while (!heap.empty()) {
      // Named copies, not structured bindings: clang before 16 cannot capture a binding in a lambda.
      const double d = heap.top().first;
      const std::uint32_t c = heap.top().second;
      heap.pop();
      if (d > dist[c]) continue;
      bool found = false;
      for_each_neighbour(g_, c, true, [&](std::uint32_t n, int, int, int, double) {
        if (!found && cls(n) == FrontierCell::Unknown) {
          const std::int32_t id = frontier_at(n);
          found = id != kNone && large_enough(id);
        }
      });
      if (found) return cell = c, distance = d, true;
      for_each_neighbour(g_, c, false, [&](std::uint32_t n, int ox, int oy, int oz, double step) {
        if (!clear_step(c, ox, oy, oz)) return;
        const double nd = d + step * g_.resolution;
        if (nd < dist[n]) dist[n] = nd, heap.push({nd, n});
      });
    }
    return false;
  }

  std::vector<Frontier> take(const std::vector<std::int32_t>& ids) {
    std::vector<Frontier> out;
    for (std::int32_t id : ids)
      if (large_enough(id)) out.push_back(std::move(frontiers_[static_cast<std::size_t>(id)]));
    return out;
  }

 private:
  const EvidenceGrid& belief_;
  const GridGeometry& g_;
  Pose robot_;
  double min_cells_;
  std::vector<std::int32_t> frontier_of_;  ///< per cell: the frontier it is in, or kNone
  std::vector<std::uint8_t> free_side_;    ///< per cell: already some frontier's free side
  std::vector<Frontier> frontiers_;
};

double straight_line(const GridGeometry& g, const Pose& node, const double point[3]) {
  const double dx = node.x - point[0], dy = node.y - point[1], dz = g.volumetric() ? node.z - point[2] : 0.0;
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

/// The feasible node of highest score (ties: the lowest index), with every score kept for the report.
int best_scored(const std::vector<int>& feasible, std::vector<double>& scores,
                const std::function<double(int)>& score) {
  scores.resize(feasible.size());
  std::size_t best = 0;
  for (std::size_t i = 0; i < feasible.size(); ++i) {
    scores[i] = score(feasible[i]);
    if (scores[i] > scores[best]) best = i;
  }
  return feasible[best];
}

int least_travel(const Episode& ep, const std::vector<int>& feasible, std::vector<double>& scores) {
  return best_scored(feasible, scores, [&](int a) { return -ep.travel_cost(a); });
}

nlohmann::json settings_json(const FrontierSettings& s) {
  return {{"potential_scale", s.potential_scale},
          {"gain_scale", s.gain_scale},
          {"min_size", s.min_size},
          {"goal", s.goal_closest ? "closest" : "centroid"}};
}

}  // namespace

std::vector<Frontier> find_frontiers(const EvidenceGrid& belief, const Pose& robot, double min_size) {
  FrontierSearch search(belief, robot, min_size);
  std::uint32_t start;
  if (!search.start(start)) return {};
  std::vector<std::int32_t> met;
  search.search_all(start, met);
  return search.take(met);
}

bool nearest_frontier_cell(const EvidenceGrid& belief, const Pose& robot, double min_size, std::uint32_t& cell,
                           double& distance) {
  FrontierSearch search(belief, robot, min_size);
  std::uint32_t start;
  return search.start(start) && search.nearest(start, cell, distance);
}

int FrontierNearestPolicy::select(const Episode& ep, const std::vector<int>& feasible, Rng&) {
  const Pose& robot = ep.instance.nodes[static_cast<std::size_t>(ep.current())];
  std::uint32_t cell;
  double distance;
  if (!nearest_frontier_cell(ep.belief, robot, settings_.min_size, cell, distance))
    return least_travel(ep, feasible, last_scores_);
  const GridGeometry& g = ep.belief.geometry();
  int x, y, z;
  g.coords(cell, x, y, z);
  const double target[3] = {g.cell_center_x(x), g.cell_center_y(y), g.volumetric() ? g.cell_center_z(z) : 0.0};
  return best_scored(feasible, last_scores_,
                     [&](int a) { return -straight_line(g, ep.instance.nodes[static_cast<std::size_t>(a)], target); });
}

std::string FrontierNearestPolicy::about() const {
  return nlohmann::json{{"kind", "baseline"},
                        {"what", "frontier exploration (Yamauchi 1997): the node nearest the nearest frontier"},
                        {"min_size", settings_.min_size}}
      .dump();
}

int FrontierCostPolicy::select(const Episode& ep, const std::vector<int>& feasible, Rng&) {
  const Pose& robot = ep.instance.nodes[static_cast<std::size_t>(ep.current())];
  const std::vector<Frontier> frontiers = find_frontiers(ep.belief, robot, settings_.min_size);
  if (frontiers.empty()) return least_travel(ep, feasible, last_scores_);
  const double r = ep.belief.geometry().resolution;
  const Frontier* best = nullptr;
  double best_cost = std::numeric_limits<double>::infinity();
  for (const Frontier& f : frontiers) {  // ties: the one the search met first
    const double cost =
        settings_.potential_scale * f.min_distance * r - settings_.gain_scale * static_cast<double>(f.cells.size()) * r;
    if (cost < best_cost) best_cost = cost, best = &f;
  }
  const GridGeometry& g = ep.belief.geometry();
  const double* goal = settings_.goal_closest ? best->closest : best->centroid;
  return best_scored(feasible, last_scores_,
                     [&](int a) { return -straight_line(g, ep.instance.nodes[static_cast<std::size_t>(a)], goal); });
}

std::string FrontierCostPolicy::about() const {
  nlohmann::json j = settings_json(settings_);
  j["kind"] = "baseline";
  j["what"] = "frontier exploration (ROS explore_lite): the node nearest the cheapest frontier";
  return j.dump();
}

}  // namespace explore
