#pragma once
// The robot's sensors as a user configures and reads them: the simulated 2D laser and depth camera, the
// scans a real sensor reports (LaserScan, DepthImage, PointCloud), and the simulated scans themselves
// (simulate_laser_scan, render_depth_image) for a simulated robot.
#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "explore/geometry.h"
#include "explore/grid.h"

namespace explore {

struct LaserConfig {
  double fov_deg = 90.0;  ///< field of view, centred on the node's heading (degrees, (0, 360])
  int rays = 64;          ///< number of rays, evenly spread: angle_i = heading − fov/2 + fov·(i + ½)/rays
  double range = 50.0;    ///< maximum range in metres
};

/// One 2D laser scan as a real sensor reports it (sensor_msgs/LaserScan without the timing): ray i
/// leaves the sensor at `angles[i]` radians counter-clockwise from its heading and returned at
/// `ranges[i]` metres. A range that is not finite, not positive, or not below the sensor's maximum
/// range is a ray without a return: the cells along it up to the maximum range are seen free.
struct LaserScan {
  std::vector<double> angles;
  std::vector<double> ranges;
};

/// Throws InputError naming the field (prefix e.g. "sensor.") for a non-positive value.
void validate(const LaserConfig& config, const std::string& prefix);

/// The scan the simulated laser would report from `pose` in `world`: the rays of compute_laser_view,
/// each with the distance at which it enters its first occupied cell, or +inf (no return) when it
/// reaches the maximum range, the border or an Outside cell first.
LaserScan simulate_laser_scan(const World& world, const Pose& pose, const LaserConfig& laser);

/// The ray angles simulate_laser_scan reports from `pose` (relative to its heading), bit for bit: what a
/// scan of this laser whose angles arrive rounded (sensor_msgs/LaserScan's float32) is integrated with.
std::vector<double> laser_ray_offsets(const Pose& pose, const LaserConfig& laser);

/// Pinhole depth camera. Defaults: a Microsoft Kinect v1 / Asus Xtion at VGA (the sensor of the paper's
/// 3D experiment): 640 × 480 pixels, f = 525 px, principal point at the image centre, returns between
/// 0.5 m and 4 m. Pixel (u, v) sees along the optical-frame direction ((u − cx)/fx, (v − cy)/fy, 1);
/// the optical frame is z forward, x right, y down, and the pose's body frame (x forward, z up) maps
/// onto it. Information gain and belief updates use every `stride`-th pixel in each direction: pixel
/// (i·stride + stride/2, j·stride + stride/2), so 80 × 60 = 4800 rays by default.
struct CameraConfig {
  int width = 640;
  int height = 480;
  double fx = 525.0, fy = 525.0;  ///< focal lengths in pixels
  double cx = 319.5, cy = 239.5;  ///< principal point in pixels
  double min_range = 0.5;         ///< metres along the ray: nearer surfaces give no return
  double max_range = 4.0;         ///< metres along the ray: the ray ends here without a return
  int stride = 8;                 ///< ray subsampling in pixels (1 = every pixel)

  int rays_x() const { return (width + stride - 1) / stride; }
  int rays_y() const { return (height + stride - 1) / stride; }
  int ray_count() const { return rays_x() * rays_y(); }
  /// Pixel of ray (i, j) in the subsampled image.
  int pixel_u(int i) const { return std::min(width - 1, i * stride + stride / 2); }
  int pixel_v(int j) const { return std::min(height - 1, j * stride + stride / 2); }
};

/// Throws InputError naming the field (prefix e.g. "sensor.camera.").
void validate(const CameraConfig& config, const std::string& prefix);

/// Unit direction in the world frame of the ray through pixel (u, v).
Vec3 pixel_direction(const CameraConfig& camera, const Pose& pose, double u, double v);

/// A depth image: z-depth in metres per pixel (row-major, width × height), 0 where there is no return.
struct DepthImage {
  int width = 0, height = 0;
  std::vector<float> depth;
  float at(int u, int v) const { return depth[static_cast<std::size_t>(v) * width + u]; }
};

/// Renders the full-resolution depth image of the ground truth seen from `pose` (every pixel is ray
/// cast, regardless of `stride`; what a simulated Kinect would report).
DepthImage render_depth_image(const World& world, const Pose& pose, const CameraConfig& camera);

/// A point cloud from a depth sensor, in the sensor's body frame B (x forward, y left, z up, as Pose):
/// for a ROS sensor_msgs/PointCloud2, transform the points into that frame first (an optical-frame
/// cloud: body = (z, −x, −y) of the optical point).
struct PointCloud {
  std::vector<Vec3> points;
};

/// Back-projects every pixel with a return into a world-frame point cloud.
std::vector<Vec3> depth_to_points(const DepthImage& image, const Pose& pose, const CameraConfig& camera);

enum class SensorKind { Laser, DepthCamera };

struct SensorConfig {
  SensorConfig() = default;
  /// A laser or a camera alone converts implicitly: build_instance(world, nodes, LaserConfig{}, ...).
  SensorConfig(const LaserConfig& l) : kind(SensorKind::Laser), laser(l) {}  // NOLINT(google-explicit-constructor)
  SensorConfig(const CameraConfig& c)
      : kind(SensorKind::DepthCamera), camera(c) {}  // NOLINT(google-explicit-constructor)

  SensorKind kind = SensorKind::Laser;  ///< sensor.type: "laser" (2D worlds) or "depth_camera" (3D worlds)
  LaserConfig laser;                    ///< sensor.fov_deg, sensor.rays, sensor.range
  CameraConfig camera;                  ///< sensor.camera.*
};

const char* sensor_kind_name(SensorKind kind);

}  // namespace explore
