#include "explore/episode/instance.h"

#include <algorithm>

#include "explore/error.h"
#include "explore/sensor/ray_cells.h"

namespace explore {

CellBox view_box(const GridGeometry& g, const NodeView& view) {
  const RayCells& rays = view.cells;
  // A coded ray steps to face neighbours, so each code moves one coordinate by ±1: the coordinates follow
  // from the ray's first cell without a division per cell (the ROS node's first map casts 300 views).
  // Other steps (rays built by hand), or a grid of width 1 or height 1 where two steps coincide, take
  // the general way.
  const std::uint32_t w = static_cast<std::uint32_t>(g.width),
                      wh = static_cast<std::uint32_t>(g.width) * static_cast<std::uint32_t>(g.height);
  bool faces = rays.coded() && g.width > 1 && g.height > 1;
  int move[256][3] = {};
  for (std::size_t k = 0; faces && k < rays.steps().size(); ++k) {
    const std::uint32_t step = rays.steps()[k];
    int* m = move[k];
    if (step == 1u)
      m[0] = 1;
    else if (step == ~0u)
      m[0] = -1;
    else if (step == w)
      m[1] = 1;
    else if (step == 0u - w)
      m[1] = -1;
    else if (g.volumetric() && step == wh)
      m[2] = 1;
    else if (g.volumetric() && step == 0u - wh)
      m[2] = -1;
    else
      faces = false;
  }
  CellBox box;
  if (!faces) {
    for (std::size_t r = 0; r < view.ray_count(); ++r)
      view.cells.for_each_cell(r, [&](std::uint32_t c) { box.add(g, c); });
    return box;
  }
  // A ray that never steps both ways along an axis (a straight traversal) has the box of its two ends:
  // its last cell and the codes it used are two cheap running sums (a face view has at most 6 codes,
  // so `used` holds them all).
  std::uint32_t opposite[256] = {};  // per code: the bit of the code of the opposite step, if the view has one
  for (std::size_t k = 0; k < rays.steps().size(); ++k)
    for (std::size_t j = 0; j < rays.steps().size(); ++j)
      if (rays.steps()[j] == 0u - rays.steps()[k]) opposite[k] = 1u << j;
  const std::uint32_t* steps = rays.steps().data();
  for (std::size_t r = 0; r < view.ray_count(); ++r) {
    const std::uint32_t b = rays.begin(r), e = rays.end(r);
    if (b == e) continue;
    box.add(g, rays.first_cell(r));
    std::uint32_t last = rays.first_cell(r), used = 0;
    for (std::uint32_t i = b + 1; i < e; ++i) {
      const std::uint8_t c = rays.code(i);
      last += steps[c];
      used |= 1u << c;
    }
    bool straight = true;
    for (std::size_t k = 0; k < rays.steps().size(); ++k)
      if ((used >> k & 1) && (used & opposite[k])) straight = false;
    if (straight) {
      box.add(g, last);
      continue;
    }
    int x[3];
    g.coords(rays.first_cell(r), x[0], x[1], x[2]);
    for (std::uint32_t i = b + 1; i < e; ++i) {
      const int* m = move[rays.code(i)];
      for (int k = 0; k < 3; ++k) {
        x[k] += m[k];
        box.lo[k] = std::min(box.lo[k], x[k]);
        box.hi[k] = std::max(box.hi[k], x[k]);
      }
    }
  }
  return box;
}

std::size_t ProblemInstance::heap_bytes() const {
  std::size_t bytes =
      nodes.capacity() * sizeof(Pose) + views.capacity() * sizeof(NodeView) +
      object_hits.capacity() * sizeof(object_hits[0]) +
      (object_cells.capacity() + object_node_begin.capacity() + object_nodes.capacity()) * sizeof(std::uint32_t) +
      label.capacity() + distances.capacity() * sizeof(double) + view_boxes.capacity() * sizeof(CellBox);
  for (const NodeView& v : views) bytes += v.heap_bytes();
  for (const auto& hits : object_hits) bytes += hits.capacity() * sizeof(std::uint32_t);
  return bytes;
}

std::vector<double> distance_table(const std::vector<Pose>& nodes) {
  const std::size_t n = nodes.size();
  if (n > kMaxDistanceTableNodes) return {};  // 8·n² bytes would be too many: compute on the fly
  std::vector<double> table(n * n);
  // distance() is symmetric bit for bit (a − b is exactly −(b − a), and hypot and squares ignore the
  // sign), so each pair is computed once.
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a; b < n; ++b) table[a * n + b] = table[b * n + a] = explore::distance(nodes[a], nodes[b]);
  return table;
}

void index_object_nodes(ProblemInstance& inst) {
  inst.object_node_begin.assign(inst.object_count() + 1, 0);
  for (const auto& hits : inst.object_hits)
    for (std::uint32_t id : hits) ++inst.object_node_begin[id + 1];
  for (std::size_t o = 0; o < inst.object_count(); ++o) inst.object_node_begin[o + 1] += inst.object_node_begin[o];
  inst.object_nodes.resize(inst.object_node_begin.back());
  std::vector<std::uint32_t> next(inst.object_node_begin.begin(), inst.object_node_begin.end() - 1);
  for (std::uint32_t n = 0; n < inst.object_hits.size(); ++n)
    for (std::uint32_t id : inst.object_hits[n]) inst.object_nodes[next[id]++] = n;
}

namespace {

/// Dense object ids of the world's occupied cells (-1 elsewhere), filling object_cells.
std::vector<std::int32_t> number_objects(ProblemInstance& inst) {
  const auto& cells = inst.world->cells;
  std::vector<std::int32_t> dense(cells.size(), -1);
  for (std::uint32_t i = 0; i < cells.size(); ++i)
    if (cells[i] == CellState::Occupied) {
      dense[i] = static_cast<std::int32_t>(inst.object_cells.size());
      inst.object_cells.push_back(i);
    }
  return dense;
}

/// Sets coverable from object_hits and indexes them; throws if no node sees an object.
void finish_coverage(ProblemInstance& inst) {
  std::vector<std::uint8_t> seen(inst.object_cells.size(), 0);
  for (const auto& hits : inst.object_hits)
    for (std::uint32_t id : hits) seen[id] = 1;
  inst.coverable = static_cast<std::size_t>(std::count(seen.begin(), seen.end(), 1));
  if (inst.coverable == 0)
    throw InputError(inst.label + ": no node sees any object cell, so the reward F(V) normalisation is undefined " +
                     std::string(inst.world->geometry.volumetric() ? "(check views.* and sensor.camera.max_range)"
                                                                   : "(raise nodes or sensor.range)"));
  index_object_nodes(inst);
}

}  // namespace

void recount_coverage(ProblemInstance& inst, const std::vector<std::vector<std::uint32_t>>& hit_cells) {
  inst.object_cells.clear();
  const std::vector<std::int32_t> dense = number_objects(inst);
  inst.object_hits.resize(hit_cells.size());
  for (std::size_t n = 0; n < hit_cells.size(); ++n) {
    inst.object_hits[n].resize(hit_cells[n].size());
    for (std::size_t i = 0; i < hit_cells[n].size(); ++i)
      inst.object_hits[n][i] = static_cast<std::uint32_t>(dense[hit_cells[n][i]]);
  }
  finish_coverage(inst);
}

ProblemInstance build_coverage_instance(std::shared_ptr<const World> world, std::vector<Pose> nodes,
                                        const SensorConfig& sensor, std::string label, std::vector<double> distances) {
  ProblemInstance inst;
  inst.world = std::move(world);
  inst.nodes = std::move(nodes);
  inst.label = std::move(label);
  inst.distances = std::move(distances);
  std::vector<std::vector<std::uint32_t>> hits;
  hits.reserve(inst.nodes.size());
  for (const Pose& pose : inst.nodes) hits.push_back(node_hit_cells(*inst.world, pose, sensor));
  recount_coverage(inst, hits);
  return inst;
}

ProblemInstance build_instance(std::shared_ptr<const World> world, std::vector<Pose> nodes, const SensorConfig& sensor,
                               std::string label) {
  return build_instance(std::move(world), std::move(nodes), sensor, std::move(label), TravelCost::Euclidean, 1);
}

ProblemInstance build_instance(std::shared_ptr<const World> world, std::vector<Pose> nodes, const SensorConfig& sensor,
                               std::string label, TravelCost travel, int threads, const World* travel_world) {
  if (travel == TravelCost::Geodesic && nodes.size() > kMaxDistanceTableNodes)
    throw InputError("travel.cost: geodesic travel needs a distance table, which holds at most " +
                     std::to_string(kMaxDistanceTableNodes) + " nodes (nodes is " + std::to_string(nodes.size()) + ")");
  ProblemInstance inst;
  inst.world = std::move(world);
  inst.nodes = std::move(nodes);
  inst.label = std::move(label);
  const std::vector<std::int32_t> dense = number_objects(inst);
  inst.views.reserve(inst.nodes.size());
  inst.object_hits.reserve(inst.nodes.size());
  for (const Pose& pose : inst.nodes) {
    inst.views.push_back(compute_node_view(*inst.world, pose, sensor));
    std::vector<std::uint32_t> hits;
    for (std::uint32_t c : inst.views.back().hit_cells) hits.push_back(static_cast<std::uint32_t>(dense[c]));
    inst.object_hits.push_back(std::move(hits));
  }
  finish_coverage(inst);
  inst.view_boxes.reserve(inst.views.size());
  for (const NodeView& view : inst.views) inst.view_boxes.push_back(view_box(inst.world->geometry, view));
  inst.distances = travel == TravelCost::Geodesic ? geodesic_distance_table(travel_world ? *travel_world : *inst.world,
                                                                            inst.nodes, threads, inst.label)
                                                  : distance_table(inst.nodes);
  return inst;
}

}  // namespace explore
