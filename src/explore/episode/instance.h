#pragma once
// A problem instance: one ground-truth world with one node set, and everything about it that stays
// fixed during an episode (per-node ray geometry, true measurements, covered objects).
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "explore/sensor/sensor.h"
#include "explore/world/geodesic.h"
#include "explore/grid.h"
#include "explore/views.h"

namespace explore {

/// Node sets up to this size get a distance table (8 · 2048² bytes = 32 MiB at most).
constexpr std::size_t kMaxDistanceTableNodes = 2048;

/// Whether a travel cost is a way there at all: geodesic travel is +inf between nodes that cannot reach
/// each other, which an unbounded budget (+inf) would otherwise cover.
inline bool reachable(double travel_cost) { return travel_cost < std::numeric_limits<double>::infinity(); }

/// Axis-aligned box of grid cells, inclusive bounds (cell coordinates).
struct CellBox {
  int lo[3] = {0, 0, 0};
  int hi[3] = {-1, -1, -1};  ///< lo > hi: empty
  bool empty() const { return lo[0] > hi[0]; }
  bool overlaps(const CellBox& o) const {
    for (int k = 0; k < 3; ++k)
      if (hi[k] < o.lo[k] || o.hi[k] < lo[k]) return false;
    return true;
  }
  /// Grows the box to hold cell `c` of grid `g`.
  void add(const GridGeometry& g, std::uint32_t c) {
    int xyz[3];
    g.coords(c, xyz[0], xyz[1], xyz[2]);
    const bool first = empty();
    for (int k = 0; k < 3; ++k) {
      if (first || xyz[k] < lo[k]) lo[k] = xyz[k];
      if (first || xyz[k] > hi[k]) hi[k] = xyz[k];
    }
  }
};

struct ProblemInstance {
  std::shared_ptr<const World> world;
  std::vector<Pose> nodes;                              ///< node 0 is the start node v_s
  std::vector<NodeView> views;                          ///< one per node
  std::vector<std::vector<std::uint32_t>> object_hits;  ///< per node: dense ids of object cells it covers
  std::vector<std::uint32_t> object_cells;              ///< dense object id -> cell index
  /// The inverse of object_hits (compressed rows): object o is covered by nodes
  /// object_nodes[object_node_begin[o] .. object_node_begin[o + 1]). The oracle uses it to update only
  /// the marginal gains an addition changed. Empty for a hand-built instance (gains are then recounted).
  std::vector<std::uint32_t> object_node_begin, object_nodes;
  std::size_t coverable = 0;  ///< F(V) in cells: objects covered by all nodes together
  std::string label;          ///< e.g. "parallel_lines seed 5 / node set 2"
  /// Travel cost between every pair of nodes, row-major (|A|² doubles, filled by build_instance;
  /// Euclidean, or geodesic through the free cells with +inf between nodes that cannot reach each other): the
  /// oracle's route search and every feasibility check read it, and computing it on the fly (hypot) was
  /// a fifth of training time. Empty for a hand-built instance or above kMaxDistanceTableNodes nodes;
  /// distances are then computed when asked, with the same function (so the same values).
  std::vector<double> distances;
  /// Per node, the box around every cell of its view's rays: a belief update by one view can change the
  /// information gain of another only if their boxes overlap (both read and write ray cells only), which
  /// lets an episode keep gains of distant views. Empty for a hand-built instance (nothing is kept).
  std::vector<CellBox> view_boxes;

  std::size_t object_count() const { return object_cells.size(); }
  /// Bytes this instance holds on the heap, its world apart (shared, and counted with the episodes):
  /// mostly its views.
  std::size_t heap_bytes() const;
  double distance(int a, int b) const {
    if (distances.empty()) return explore::distance(nodes[a], nodes[b]);
    return distances[static_cast<std::size_t>(a) * nodes.size() + static_cast<std::size_t>(b)];
  }
};

/// The box around every cell of `view` (empty for a view without cells).
CellBox view_box(const GridGeometry& geometry, const NodeView& view);

/// The distance table of `nodes` (ProblemInstance::distances): empty above kMaxDistanceTableNodes.
std::vector<double> distance_table(const std::vector<Pose>& nodes);

/// Fills object_node_begin / object_nodes from object_hits.
void index_object_nodes(ProblemInstance& instance);

/// Precomputes every node's view. Throws InputError if no node sees any object (F(V) = 0), because
/// the reward normalisation ΔF / F(V) is then undefined.
ProblemInstance build_instance(std::shared_ptr<const World> world, std::vector<Pose> nodes, const SensorConfig& sensor,
                               std::string label);

/// The same, with the travel cost between nodes measured as `travel` says (world/geodesic.h; geodesic
/// distances are computed on `threads` threads and need at most kMaxDistanceTableNodes nodes). Geodesic
/// distances are measured in `travel_world` where given (the world as a robot with a footprint drives
/// it, inflate_obstacles), in `world` otherwise.
ProblemInstance build_instance(std::shared_ptr<const World> world, std::vector<Pose> nodes, const SensorConfig& sensor,
                               std::string label, TravelCost travel, int threads, const World* travel_world = nullptr);

/// The coverage part of build_instance(world, nodes, sensor, label) alone: object_hits, object_cells,
/// coverable, the object -> nodes index and the given `distances` (those of the same nodes in another
/// world), without views or view boxes. What a planner that hallucinates `world` needs. Throws
/// InputError as build_instance does when no node sees an object.
ProblemInstance build_coverage_instance(std::shared_ptr<const World> world, std::vector<Pose> nodes,
                                        const SensorConfig& sensor, std::string label, std::vector<double> distances);

/// Recounts the coverage part of `instance` (object_cells, object_hits, coverable, the object -> nodes
/// index) on its world as it is now, from `hit_cells`: per node, the cells its view hits there
/// (node_hit_cells). Views, view boxes and distances are left alone. What a planner whose hallucinated
/// world changes in place needs (the hallucinating oracle's composite posterior). Throws InputError as
/// build_instance does when no node sees an object.
void recount_coverage(ProblemInstance& instance, const std::vector<std::vector<std::uint32_t>>& hit_cells);

/// Objects node `n` would newly cover given `covered` (one flag per object id).
inline std::size_t newly_covered(const ProblemInstance& inst, const std::vector<std::uint8_t>& covered, int n) {
  std::size_t g = 0;
  for (std::uint32_t id : inst.object_hits[n]) g += covered[id] == 0;
  return g;
}

/// Marks node `n`'s objects in `covered`; returns how many were new.
inline std::size_t cover_node(const ProblemInstance& inst, std::vector<std::uint8_t>& covered, int n) {
  std::size_t g = 0;
  for (std::uint32_t id : inst.object_hits[n])
    if (!covered[id]) covered[id] = 1, ++g;
  return g;
}

/// Set of covered objects during an episode (ground truth; only clairvoyant policies may read it).
class CoverageTracker {
 public:
  explicit CoverageTracker(const ProblemInstance& instance)
      : instance_(&instance), covered_(instance.object_count(), 0) {}
  /// Objects node `n` would newly cover.
  std::size_t marginal(int n) const { return newly_covered(*instance_, covered_, n); }
  /// Marks node `n`'s objects covered and returns how many were new.
  std::size_t add(int n) {
    const std::size_t gain = cover_node(*instance_, covered_, n);
    count_ += gain;
    return gain;
  }
  std::size_t count() const { return count_; }
  const std::vector<std::uint8_t>& covered() const { return covered_; }

 private:
  const ProblemInstance* instance_;
  std::vector<std::uint8_t> covered_;
  std::size_t count_ = 0;
};

}  // namespace explore
