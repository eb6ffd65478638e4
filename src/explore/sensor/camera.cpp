#include "explore/sensor/camera.h"

#include <cmath>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "explore/error.h"
#include "explore/sensor/traversal.h"

namespace explore {

void validate(const CameraConfig& c, const std::string& prefix) {
  if (c.width < 1 || c.width > 10000) throw InputError(prefix + "width: must be in [1, 10000] pixels");
  if (c.height < 1 || c.height > 10000) throw InputError(prefix + "height: must be in [1, 10000] pixels");
  if (!(c.fx > 0 && std::isfinite(c.fx))) throw InputError(prefix + "fx: must be a positive focal length in pixels");
  if (!(c.fy > 0 && std::isfinite(c.fy))) throw InputError(prefix + "fy: must be a positive focal length in pixels");
  if (!std::isfinite(c.cx)) throw InputError(prefix + "cx: must be finite");
  if (!std::isfinite(c.cy)) throw InputError(prefix + "cy: must be finite");
  if (!(c.min_range >= 0)) throw InputError(prefix + "min_range: must be >= 0");
  if (!(c.max_range > c.min_range && std::isfinite(c.max_range)))
    throw InputError(prefix + "max_range: must be finite and above min_range");
  if (c.stride < 1 || c.stride > std::max(c.width, c.height))
    throw InputError(prefix + "stride: must be in [1, image size]");
}

namespace {

/// Length of the optical-frame direction ((u − cx)/fx, (v − cy)/fy, 1): ray length per metre of z-depth.
double length_per_depth(const CameraConfig& c, double u, double v) {
  const double a = (u - c.cx) / c.fx, b = (v - c.cy) / c.fy;
  return std::sqrt(a * a + b * b + 1.0);
}

/// M d for a row-major 3 x 3 matrix M.
Vec3 rotate(const std::array<double, 9>& M, const Vec3& d) {
  return {M[0] * d[0] + M[1] * d[1] + M[2] * d[2], M[3] * d[0] + M[4] * d[1] + M[5] * d[2],
          M[6] * d[0] + M[7] * d[1] + M[8] * d[2]};
}

/// Frames: W the world, B the camera body (x forward, y left, z up; explore::Pose), C the optical frame
/// (z forward, x right, y down). R_W_B takes body-frame directions to the world frame.
Vec3 direction(const CameraConfig& c, const std::array<double, 9>& R_W_B, double u, double v) {
  const double a = (u - c.cx) / c.fx, b = (v - c.cy) / c.fy, n = std::sqrt(a * a + b * b + 1.0);
  return rotate(R_W_B, {1.0 / n, -a / n, -b / n});  // optical (a, b, 1) in the body frame B
}

void check_world(const World& world) {
  if (!world.geometry.volumetric()) throw InputError(world.source + ": the depth camera needs a 3D world");
}

/// One ray's cells to max range (stopping at the border or an Outside voxel); calls on_cell(voxel
/// index, entry distance, direction) for each (traverse_ray_3d_indexed), which returns false to stop early.
template <class OnCell>
void walk(const World& world, const Pose& p, const Vec3& d, double range, OnCell&& on_cell) {
  traverse_ray_3d_indexed(world.geometry, p.x, p.y, p.z, d[0], d[1], d[2], range,
                          [&](std::uint32_t idx, double t, int direction) {
                            if (world.cells[idx] == CellState::Outside) return false;
                            if constexpr (std::is_invocable_v<OnCell, std::uint32_t, double, int>)
                              return on_cell(idx, t, direction);
                            else
                              return on_cell(idx, t);
                          });
}

}  // namespace

Vec3 pixel_direction(const CameraConfig& c, const Pose& p, double u, double v) {
  return direction(c, pose_rotation(p), u, v);
}

NodeView compute_camera_view(const World& world, const Pose& pose, const CameraConfig& c) {
  check_world(world);
  const auto R_W_B = pose_rotation(pose);
  NodeView view;
  RayCells::Builder rays;
  view.ray_hit.reserve(c.ray_count());
  view.ray_free_end.reserve(c.ray_count());
  // One ray's voxels and entry faces, then appended to the view at once (RayCells::Builder::push_ray).
  // A segment crosses at most √3 voxels per voxel length, plus its first ones.
  const auto most = static_cast<std::size_t>(3.0 * c.max_range / world.geometry.resolution) + 8;
  std::vector<std::uint32_t> ray_cells(most), ray_dirs(most);
  for (int j = 0; j < c.rays_y(); ++j)
    for (int i = 0; i < c.rays_x(); ++i) {
      const Vec3 d = direction(c, R_W_B, c.pixel_u(i), c.pixel_v(j));
      const std::uint32_t begin = rays.begin_ray();
      std::uint32_t hit = UINT32_MAX;
      double hit_t = 0.0;
      std::uint32_t* cells_out = ray_cells.data();
      std::uint32_t* dirs_out = ray_dirs.data();
      std::size_t n = 0;
      walk(world, pose, d, c.max_range, [&](std::uint32_t idx, double t, int direction) {
        if (hit == UINT32_MAX && world.cells[idx] == CellState::Occupied) {
          hit = begin + static_cast<std::uint32_t>(n);
          hit_t = t;
        }
        cells_out[n] = idx;
        dirs_out[n] = static_cast<std::uint32_t>(direction);
        if (++n == most) throw std::logic_error("compute_camera_view: a ray crossed more voxels than a segment can");
        return true;
      });
      rays.push_ray(cells_out, dirs_out, n);
      const auto end = rays.size();
      if (hit != UINT32_MAX && hit_t < c.min_range) {  // too near: the camera reports nothing
        view.ray_hit.push_back(end);
        view.ray_free_end.push_back(begin);
      } else {
        view.ray_hit.push_back(hit == UINT32_MAX ? end : hit);
        view.ray_free_end.push_back(hit == UINT32_MAX ? end : hit);
      }
    }
  view.cells = rays.finish();
  view.collect_hit_cells();
  return view;
}

namespace {

/// compute_recorded_view, and with `on_object = false` the view of a depth image in a region whose
/// objects are unknown (depth_image_view): the returned point's voxel is hit whatever the world holds.
NodeView depth_view(const World& world, const Pose& pose, const CameraConfig& c, const std::vector<float>& ray_depth,
                    bool on_object) {
  const auto& g = world.geometry;
  const auto R_W_B = pose_rotation(pose);
  NodeView view;
  RayCells::Builder rays;
  std::size_t r = 0;
  for (int j = 0; j < c.rays_y(); ++j)
    for (int i = 0; i < c.rays_x(); ++i, ++r) {
      const double u = c.pixel_u(i), v = c.pixel_v(j);
      const Vec3 d = direction(c, R_W_B, u, v);
      const std::uint32_t begin = rays.begin_ray();
      const double length = ray_depth[r] * length_per_depth(c, u, v);
      // The returned point's voxel; the ray's cells up to it were seen free.
      std::int64_t target = -1;
      if (ray_depth[r] > 0 && length >= c.min_range && length <= c.max_range) {
        int vx, vy, vz;
        if (g.cell_of(pose.x + length * d[0], pose.y + length * d[1], pose.z + length * d[2], vx, vy, vz) &&
            (!on_object || world.at(vx, vy, vz) == CellState::Occupied))
          target = g.index(vx, vy, vz);
      }
      std::uint32_t hit = UINT32_MAX;
      walk(world, pose, d, c.max_range, [&](std::uint32_t idx, double t) {
        // Rounding can put the traversal's voxel sequence a hair off the point: accept its voxel within
        // one voxel of the returned distance.
        if (hit == UINT32_MAX && static_cast<std::int64_t>(idx) == target && t <= length + g.resolution)
          hit = rays.size();
        rays.push(idx);
        return true;
      });
      const auto end = rays.size();
      view.ray_hit.push_back(hit == UINT32_MAX ? end : hit);
      view.ray_free_end.push_back(hit == UINT32_MAX ? begin : hit);  // no return: nothing seen
    }
  view.cells = rays.finish();
  view.collect_hit_cells();
  return view;
}

}  // namespace

NodeView compute_recorded_view(const World& world, const Pose& pose, const CameraConfig& c,
                               const std::vector<float>& ray_depth) {
  check_world(world);
  if (ray_depth.size() != static_cast<std::size_t>(c.ray_count()))
    throw InputError(world.source + ": recorded frame has " + std::to_string(ray_depth.size()) + " rays, camera has " +
                     std::to_string(c.ray_count()));
  return depth_view(world, pose, c, ray_depth, true);
}

NodeView depth_image_view(const World& region, const Pose& pose, const CameraConfig& c, const DepthImage& image) {
  check_world(region);
  if (image.width != c.width || image.height != c.height ||
      image.depth.size() != static_cast<std::size_t>(c.width) * static_cast<std::size_t>(c.height))
    throw InputError("depth: image of " + std::to_string(image.width) + " x " + std::to_string(image.height) +
                     " with " + std::to_string(image.depth.size()) + " pixels, but sensor.camera is " +
                     std::to_string(c.width) + " x " + std::to_string(c.height));
  std::vector<float> ray_depth;
  ray_depth.reserve(static_cast<std::size_t>(c.ray_count()));
  for (int j = 0; j < c.rays_y(); ++j)
    for (int i = 0; i < c.rays_x(); ++i) {
      const float z = image.at(c.pixel_u(i), c.pixel_v(j));
      ray_depth.push_back(std::isfinite(z) && z > 0 ? z : 0.0f);
    }
  return depth_view(region, pose, c, ray_depth, false);
}

NodeView point_cloud_view(const World& region, const Pose& pose, const CameraConfig& c, const PointCloud& cloud) {
  check_world(region);
  const auto& g = region.geometry;
  const auto R_W_B = pose_rotation(pose);
  NodeView view;
  RayCells::Builder rays;
  for (const Vec3& p_B : cloud.points) {
    if (!std::isfinite(p_B[0]) || !std::isfinite(p_B[1]) || !std::isfinite(p_B[2])) continue;
    const double length = std::sqrt(p_B[0] * p_B[0] + p_B[1] * p_B[1] + p_B[2] * p_B[2]);
    if (!(length >= c.min_range) || length == 0) continue;
    const Vec3 d = rotate(R_W_B, {p_B[0] / length, p_B[1] / length, p_B[2] / length});
    const bool returned = length <= c.max_range;
    std::int64_t target = -1;
    int vx, vy, vz;
    if (returned && g.cell_of(pose.x + length * d[0], pose.y + length * d[1], pose.z + length * d[2], vx, vy, vz))
      target = g.index(vx, vy, vz);
    rays.begin_ray();
    std::uint32_t hit = UINT32_MAX;
    double reached = 0.0;  // entry distance of the last voxel walked
    walk(region, pose, d, returned ? length : c.max_range, [&](std::uint32_t idx, double t) {
      reached = t;
      if (static_cast<std::int64_t>(idx) == target) {
        hit = rays.size();
        rays.push(idx);
        return false;  // nothing behind the point was seen
      }
      rays.push(idx);
      return true;
    });
    // Rounding can end the traversal a hair before the point's voxel: the point is still the hit.
    if (hit == UINT32_MAX && target >= 0 && reached + 2 * g.resolution >= length &&
        region.cells[static_cast<std::size_t>(target)] != CellState::Outside) {
      hit = rays.size();
      rays.push(static_cast<std::uint32_t>(target));
    }
    const auto end = rays.size();
    view.ray_hit.push_back(hit == UINT32_MAX ? end : hit);
    view.ray_free_end.push_back(hit == UINT32_MAX ? end : hit);
  }
  view.cells = rays.finish();
  view.collect_hit_cells();
  return view;
}

DepthImage render_depth_image(const World& world, const Pose& pose, const CameraConfig& c) {
  check_world(world);
  const auto R_W_B = pose_rotation(pose);
  DepthImage img;
  img.width = c.width;
  img.height = c.height;
  img.depth.assign(static_cast<std::size_t>(c.width) * c.height, 0.0f);
  for (int v = 0; v < c.height; ++v)
    for (int u = 0; u < c.width; ++u) {
      const Vec3 d = direction(c, R_W_B, u, v);
      double hit_t = -1.0;
      walk(world, pose, d, c.max_range, [&](std::uint32_t idx, double t) {
        if (world.cells[idx] != CellState::Occupied) return true;
        hit_t = t;
        return false;
      });
      if (hit_t >= c.min_range)
        img.depth[static_cast<std::size_t>(v) * c.width + u] = static_cast<float>(hit_t / length_per_depth(c, u, v));
    }
  return img;
}

std::vector<Vec3> depth_to_points(const DepthImage& img, const Pose& pose, const CameraConfig& c) {
  const auto R_W_B = pose_rotation(pose);
  std::vector<Vec3> points;
  for (int v = 0; v < img.height; ++v)
    for (int u = 0; u < img.width; ++u) {
      const float z = img.at(u, v);
      if (!(z > 0)) continue;
      const double a = (u - c.cx) / c.fx, b = (v - c.cy) / c.fy;
      const Vec3 w = rotate(R_W_B, {z, -a * z, -b * z});
      points.push_back({pose.x + w[0], pose.y + w[1], pose.z + w[2]});
    }
  return points;
}

}  // namespace explore
