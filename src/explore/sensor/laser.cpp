#include "explore/sensor/laser.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "explore/error.h"
#include "explore/geometry.h"
#include "explore/sensor/traversal.h"

namespace explore {

void validate(const LaserConfig& c, const std::string& prefix) {
  if (!(c.fov_deg > 0 && c.fov_deg <= 360)) throw InputError(prefix + "fov_deg: must be in (0, 360]");
  if (c.rays < 1) throw InputError(prefix + "rays: must be at least 1");
  if (c.rays > 100000) throw InputError(prefix + "rays: at most 100000 supported");
  if (!(c.range > 0)) throw InputError(prefix + "range: must be positive");
}

namespace {

/// Distance (metres) from (x, y), inside the grid, along unit direction (dx, dy) to the grid's border.
double grid_exit_distance(const GridGeometry& g, double x, double y, double dx, double dy) {
  double out = std::numeric_limits<double>::infinity();
  if (dx > 0) out = std::min(out, (g.origin_x + g.extent_x() - x) / dx);
  if (dx < 0) out = std::min(out, (g.origin_x - x) / dx);
  if (dy > 0) out = std::min(out, (g.origin_y + g.extent_y() - y) / dy);
  if (dy < 0) out = std::min(out, (g.origin_y - y) / dy);
  return out;
}

/// Angle of ray r: heading − fov/2 + fov·(r + ½)/rays, the one formula of both casts below.
double ray_angle(const Pose& pose, const LaserConfig& laser, int r) {
  const double fov = laser.fov_deg * kPi / 180.0;
  return pose.heading - fov / 2 + fov * (r + 0.5) / laser.rays;
}

}  // namespace

NodeView compute_laser_view(const World& world, const Pose& pose, const LaserConfig& laser) {
  const auto& g = world.geometry;
  NodeView v;
  RayCells::Builder rays;
  v.ray_hit.reserve(laser.rays);
  for (int r = 0; r < laser.rays; ++r) {
    const double angle = ray_angle(pose, laser, r);
    rays.begin_ray();
    std::uint32_t hit = UINT32_MAX;
    traverse_ray(g, pose.x, pose.y, std::cos(angle), std::sin(angle), laser.range, [&](int cx, int cy) {
      const std::uint32_t idx = g.index(cx, cy);
      const CellState s = world.cells[idx];
      if (s == CellState::Outside) return false;
      if (s == CellState::Occupied && hit == UINT32_MAX) hit = rays.size();
      rays.push(idx);
      return true;
    });
    v.ray_hit.push_back(hit == UINT32_MAX ? rays.size() : hit);
  }
  v.cells = rays.finish();
  v.collect_hit_cells();
  return v;
}

std::vector<double> laser_ray_offsets(const Pose& pose, const LaserConfig& laser) {
  std::vector<double> out;
  out.reserve(static_cast<std::size_t>(laser.rays));
  for (int r = 0; r < laser.rays; ++r) out.push_back(ray_angle(pose, laser, r) - pose.heading);
  return out;
}

LaserScan simulate_laser_scan(const World& world, const Pose& pose, const LaserConfig& laser) {
  const auto& g = world.geometry;
  LaserScan scan;
  scan.angles.reserve(laser.rays);
  scan.ranges.reserve(laser.rays);
  for (int r = 0; r < laser.rays; ++r) {
    const double angle = ray_angle(pose, laser, r);
    double range = std::numeric_limits<double>::infinity();
    traverse_ray(g, pose.x, pose.y, std::cos(angle), std::sin(angle), laser.range, [&](int cx, int cy, double t) {
      const CellState s = world.cells[g.index(cx, cy)];
      if (s == CellState::Occupied) range = t;
      return s == CellState::Free;
    });
    scan.angles.push_back(angle - pose.heading);
    scan.ranges.push_back(range);
  }
  return scan;
}

NodeView laser_scan_view(const World& region, const Pose& pose, const LaserScan& scan, const LaserConfig& laser) {
  if (scan.angles.size() != scan.ranges.size())
    throw InputError("scan.ranges: " + std::to_string(scan.ranges.size()) + " ranges for " +
                     std::to_string(scan.angles.size()) + " angles");
  constexpr double kBeyondSurface = 1e-6;  // metres: a return on a cell face belongs to the cell behind it
  const auto& g = region.geometry;
  NodeView v;
  RayCells::Builder rays;
  v.ray_hit.reserve(scan.angles.size());
  for (std::size_t r = 0; r < scan.angles.size(); ++r) {
    if (!std::isfinite(scan.angles[r])) throw InputError("scan.angles: angle " + std::to_string(r) + " is not finite");
    const double range = scan.ranges[r];
    const bool returned = std::isfinite(range) && range > 0 && range < laser.range;
    const double angle = pose.heading + scan.angles[r];
    const std::uint32_t begin = rays.begin_ray();
    const double dx = std::cos(angle), dy = std::sin(angle);
    const double at = range + kBeyondSurface;  // the point whose cell is hit
    std::uint32_t hit = UINT32_MAX;
    double end = std::min(laser.range, grid_exit_distance(g, pose.x, pose.y, dx, dy));  // where the cells end
    traverse_ray(g, pose.x, pose.y, dx, dy, laser.range, [&](int cx, int cy, double t) {
      // Entering a cell beyond the point: the point lay in the cell before.
      if (returned && hit == UINT32_MAX && t > at) hit = rays.size() - 1;
      const std::uint32_t idx = g.index(cx, cy);
      if (region.cells[idx] == CellState::Outside) return end = t, false;
      rays.push(idx);
      return true;
    });
    if (returned && hit == UINT32_MAX && rays.size() > begin && at < end)
      hit = rays.size() - 1;  // the point lies in the last cell
    v.ray_hit.push_back(hit == UINT32_MAX ? rays.size() : hit);
  }
  v.cells = rays.finish();
  v.collect_hit_cells();
  return v;
}

std::vector<std::uint32_t> laser_hit_cells(const World& world, const Pose& pose, const LaserConfig& laser) {
  const auto& g = world.geometry;
  std::vector<std::uint32_t> hits;
  for (int r = 0; r < laser.rays; ++r) {
    const double angle = ray_angle(pose, laser, r);
    traverse_ray(g, pose.x, pose.y, std::cos(angle), std::sin(angle), laser.range, [&](int cx, int cy) {
      const std::uint32_t idx = g.index(cx, cy);
      const CellState s = world.cells[idx];
      if (s == CellState::Occupied) hits.push_back(idx);
      return s == CellState::Free;
    });
  }
  std::sort(hits.begin(), hits.end());
  hits.erase(std::unique(hits.begin(), hits.end()), hits.end());
  return hits;
}

}  // namespace explore
