#include "explore/sensor/laser.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "explore/core/error.h"
#include "explore/core/geometry.h"
#include "explore/sensor/traversal.h"

namespace explore {

void validate(const LaserConfig& c, const std::string& prefix) {
  if (!(c.fov_deg > 0 && c.fov_deg <= 360)) throw InputError(prefix + "fov_deg: must be in (0, 360]");
  if (c.rays < 1) throw InputError(prefix + "rays: must be at least 1");
  if (c.rays > 100000) throw InputError(prefix + "rays: at most 100000 supported");
  if (!(c.range > 0)) throw InputError(prefix + "range: must be positive");
}


namespace {

/// Angle of ray r: heading − fov/2 + fov·(r + ½)/rays, the one formula of both casts below.
double ray_angle(const Pose& pose, const LaserConfig& laser, int r) {
  const double fov = laser.fov_deg * kPi / 180.0;
  return pose.heading - fov / 2 + fov * (r + 0.5) / laser.rays;
}

}  // namespace

NodeView compute_laser_view(const World& world, const Pose& pose, const LaserConfig& laser) {
  const auto& g = world.geometry;
  NodeView v;
  v.ray_begin.reserve(laser.rays + 1);
  v.ray_hit.reserve(laser.rays);
  for (int r = 0; r < laser.rays; ++r) {
    const double angle = ray_angle(pose, laser, r);
    const auto begin = static_cast<std::uint32_t>(v.cells.size());
    v.ray_begin.push_back(begin);
    std::uint32_t hit = UINT32_MAX;
    traverse_ray(g, pose.x, pose.y, std::cos(angle), std::sin(angle), laser.range, [&](int cx, int cy) {
      const std::uint32_t idx = g.index(cx, cy);
      const CellState s = world.cells[idx];
      if (s == CellState::Outside) return false;
      if (s == CellState::Occupied && hit == UINT32_MAX) hit = static_cast<std::uint32_t>(v.cells.size());
      v.cells.push_back(idx);
      return true;
    });
    v.ray_hit.push_back(hit == UINT32_MAX ? static_cast<std::uint32_t>(v.cells.size()) : hit);
  }
  v.ray_begin.push_back(static_cast<std::uint32_t>(v.cells.size()));
  v.collect_measured_cells(g.size());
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
