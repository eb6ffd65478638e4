#include "explore/views.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "explore/error.h"
#include "explore/geometry.h"
#include "explore/core/rng.h"

namespace explore {

namespace {

void check_start(const World& world, const Pose& start) {
  const auto& g = world.geometry;
  int cx, cy, cz = 0;
  std::ostringstream where;
  where << "start: pose (" << start.x << ", " << start.y;
  if (g.volumetric()) where << ", " << start.z;
  where << ") ";
  const bool inside =
      g.volumetric() ? g.cell_of(start.x, start.y, start.z, cx, cy, cz) : g.cell_of(start.x, start.y, cx, cy);
  if (!inside) throw InputError(where.str() + "is outside the world of " + world.source);
  if (world.at(cx, cy, cz) == CellState::Occupied)
    throw InputError(where.str() + "is inside an obstacle in " + world.source);
  if (world.at(cx, cy, cz) == CellState::Outside)
    throw InputError(where.str() + "lies in the unknown (outside) part of " + world.source);
}

void sample_planar(const World& world, int count, Rng& rng, std::vector<Pose>& nodes) {
  const auto& g = world.geometry;
  std::vector<std::uint32_t> free_cells;
  for (std::uint32_t i = 0; i < world.cells.size(); ++i)
    if (world.cells[i] == CellState::Free) free_cells.push_back(i);
  if (free_cells.empty()) throw InputError(world.source + ": no free cells to place nodes in");
  while (static_cast<int>(nodes.size()) < count) {
    const std::uint32_t cell = free_cells[rng.index(free_cells.size())];
    const int cx = static_cast<int>(cell % g.width), cy = static_cast<int>(cell / g.width);
    Pose p;
    p.x = g.origin_x + (cx + rng.uniform()) * g.resolution;
    p.y = g.origin_y + (cy + rng.uniform()) * g.resolution;
    p.heading = rng.uniform(-kPi, kPi);
    nodes.push_back(p);
  }
}

void sample_views(const World& world, int count, Rng& rng, const ViewSamplingConfig& vc, std::vector<Pose>& nodes) {
  const auto& g = world.geometry;
  // Bounding box of the object voxels: its centre is what ring views look at.
  int lo[3] = {g.width, g.height, g.depth}, hi[3] = {-1, -1, -1};
  for (std::uint32_t i = 0; i < world.cells.size(); ++i)
    if (world.cells[i] == CellState::Occupied) {
      int c[3];
      g.coords(i, c[0], c[1], c[2]);
      for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], c[k]), hi[k] = std::max(hi[k], c[k]);
    }
  if (hi[0] < 0) throw InputError(world.source + ": no object voxels to place views around");
  const double cx = g.origin_x + 0.5 * (lo[0] + hi[0] + 1) * g.resolution;
  const double cy = g.origin_y + 0.5 * (lo[1] + hi[1] + 1) * g.resolution;
  const double cz = g.origin_z + 0.5 * (lo[2] + hi[2] + 1) * g.resolution;
  const double floor_z = g.origin_z + lo[2] * g.resolution;
  const double jitter = vc.aim_jitter_deg * kPi / 180.0;
  const int reach = static_cast<int>(std::ceil(vc.clearance / g.resolution - 1e-9));
  // Free space with clearance: every voxel of the cube around (vx, vy, vz) within `reach` is Free.
  auto clear = [&](int vx, int vy, int vz) {
    for (int z = vz - reach; z <= vz + reach; ++z)
      for (int y = vy - reach; y <= vy + reach; ++y)
        for (int x = vx - reach; x <= vx + reach; ++x)
          if (!g.contains(x, y, z) || world.at(x, y, z) != CellState::Free) return false;
    return true;
  };
  // Rejection sampling: a draw is kept if its voxel is free. Bounded, so a band that lies entirely in
  // obstacles or outside the grid is an input error rather than a hang.
  const long max_attempts = 1000L * count + 100000L;
  long attempts = 0;
  while (static_cast<int>(nodes.size()) < count) {
    if (++attempts > max_attempts)
      throw InputError(
          world.source + ": could not place " + std::to_string(count) +
          (vc.placement == ViewPlacement::Ring
               ? " views in free space within views.radius_min..radius_max and views.height_min..height_max"
               : " views in free space with views.clearance within views.height_min..height_max"));
    Pose p;
    if (vc.placement == ViewPlacement::Ring) {
      // Uniform in the annulus: radius with density ∝ r.
      const double r = std::sqrt(rng.uniform(vc.radius_min * vc.radius_min, vc.radius_max * vc.radius_max));
      const double a = rng.uniform(-kPi, kPi);
      p.x = cx + r * std::cos(a);
      p.y = cy + r * std::sin(a);
    } else {
      p.x = g.origin_x + rng.uniform(0.0, g.extent_x());
      p.y = g.origin_y + rng.uniform(0.0, g.extent_y());
    }
    p.z = floor_z + rng.uniform(vc.height_min, vc.height_max);
    int vx, vy, vz;
    if (!g.cell_of(p.x, p.y, p.z, vx, vy, vz) || world.at(vx, vy, vz) != CellState::Free) continue;
    if (vc.placement == ViewPlacement::FreeSpace) {
      if (!clear(vx, vy, vz)) continue;
      p.heading = rng.uniform(-kPi, kPi);
      p.pitch = rng.uniform(vc.pitch_min_deg, vc.pitch_max_deg) * kPi / 180.0;
    } else {
      const double dx = cx - p.x, dy = cy - p.y, dz = cz - p.z;
      p.heading = std::atan2(dy, dx) + rng.uniform(-jitter, jitter);
      p.pitch = std::atan2(-dz, std::hypot(dx, dy)) + rng.uniform(-jitter, jitter);
    }
    nodes.push_back(p);
  }
}

void sample_frames(const World& world, int count, Rng& rng, std::vector<Pose>& nodes) {
  const auto& frames = world.frame_poses;
  std::vector<int> order(frames.size());
  std::iota(order.begin(), order.end(), 0);
  const std::size_t want = std::min(frames.size(), static_cast<std::size_t>(count) - nodes.size());
  for (std::size_t i = 0; i < want; ++i) std::swap(order[i], order[i + rng.index(order.size() - i)]);
  order.resize(want);
  std::sort(order.begin(), order.end());
  if (nodes.empty() && !order.empty()) std::swap(order[0], order[rng.index(order.size())]);
  for (int f : order) {
    Pose p = frames[f];
    p.frame = f;
    nodes.push_back(p);
  }
}

}  // namespace

const char* view_placement_name(ViewPlacement placement) {
  return placement == ViewPlacement::Ring ? "ring" : "free_space";
}

void validate(const ViewSamplingConfig& c, const std::string& prefix) {
  if (!(c.clearance >= 0 && c.clearance <= 2.0)) throw InputError(prefix + "clearance: must be in [0, 2] metres");
  if (!(c.pitch_min_deg <= c.pitch_max_deg && c.pitch_min_deg >= -90 && c.pitch_max_deg <= 90))
    throw InputError(prefix + "pitch_min_deg/pitch_max_deg: need -90 <= pitch_min_deg <= pitch_max_deg <= 90");
  if (!(c.radius_min >= 0 && c.radius_min <= c.radius_max && std::isfinite(c.radius_max)))
    throw InputError(prefix + "radius_min/radius_max: need 0 <= radius_min <= radius_max");
  if (!(c.height_min <= c.height_max && std::isfinite(c.height_min) && std::isfinite(c.height_max)))
    throw InputError(prefix + "height_min/height_max: need height_min <= height_max");
  if (!(c.aim_jitter_deg >= 0 && c.aim_jitter_deg <= 180))
    throw InputError(prefix + "aim_jitter_deg: must be in [0, 180]");
}

std::vector<Pose> sample_nodes(const World& world, int count, std::uint64_t seed, const std::optional<Pose>& start,
                               const ViewSamplingConfig& views) {
  if (count < 1) throw InputError("nodes: must be at least 1");
  std::vector<Pose> nodes;
  nodes.reserve(count);
  if (start) {
    if (world.recorded()) throw InputError("start: a recorded sequence starts at one of its own frames; drop start");
    check_start(world, *start);
    nodes.push_back(*start);
  }
  Rng rng(derive_seed(seed, "nodes"));
  if (world.recorded())
    sample_frames(world, count, rng, nodes);
  else if (world.geometry.volumetric())
    sample_views(world, count, rng, views, nodes);
  else
    sample_planar(world, count, rng, nodes);
  return nodes;
}

}  // namespace explore
