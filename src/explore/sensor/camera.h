#pragma once
// Simulated depth camera (pinhole model) for 3D worlds: ray geometry, depth images and point clouds.
#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "explore/sensor/node_view.h"
#include "explore/world/grid.h"
#include "explore/world/node_set.h"

namespace explore {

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

/// Casts the subsampled rays into the world (Amanatides–Woo in 3D): a ray's cells run to max_range,
/// the grid border or the first Outside voxel; its measurement is the first occupied voxel, counted
/// only if it lies between min_range and max_range. A surface nearer than min_range gives no return and
/// marks nothing; a ray that reaches max_range without a hit marks its cells free (unlike a recorded
/// pixel without depth, compute_recorded_view, which marks nothing).
NodeView compute_camera_view(const World& world, const Pose& pose, const CameraConfig& camera);

/// The view of a real depth frame: the same rays as compute_camera_view, but each ray's measurement is
/// the recorded depth `ray_depth[r]` (z-depth in metres along the optical axis, 0 = no return) of its
/// pixel instead of a ray cast: cells before the returned point are seen free, the point's voxel is hit.
NodeView compute_recorded_view(const World& world, const Pose& pose, const CameraConfig& camera,
                               const std::vector<float>& ray_depth);

/// A depth image: z-depth in metres per pixel (row-major, width × height), 0 where there is no return.
struct DepthImage {
  int width = 0, height = 0;
  std::vector<float> depth;
  float at(int u, int v) const { return depth[static_cast<std::size_t>(v) * width + u]; }
};

/// Renders the full-resolution depth image of the ground truth seen from `pose` (every pixel is ray
/// cast, regardless of `stride`; what a simulated Kinect would report).
DepthImage render_depth_image(const World& world, const Pose& pose, const CameraConfig& camera);

/// The view a real depth image taken at `pose` gives (the `stride` pixels of each ray, as
/// compute_recorded_view reads them), in a `region` whose Occupied voxels are ignored: each returned
/// point's voxel is hit, the voxels before it are seen free, and a pixel without a return (0, NaN, or
/// outside [min_range, max_range]) marks nothing. Throws InputError ("depth: ...") when the image is not
/// the camera's size.
NodeView depth_image_view(const World& region, const Pose& pose, const CameraConfig& camera, const DepthImage& image);

/// A point cloud from a depth sensor, in the sensor's body frame B (x forward, y left, z up, as Pose):
/// for a ROS sensor_msgs/PointCloud2, transform the points into that frame first (an optical-frame
/// cloud: body = (z, −x, −y) of the optical point).
struct PointCloud {
  std::vector<Vec3> points;
};

/// The view a point cloud taken at `pose` gives, in a `region` whose Occupied voxels are ignored: each
/// point's ray is seen free up to the point, whose voxel is hit. A point beyond camera.max_range clears
/// its ray to max_range and hits nothing (the space there was seen empty); a point nearer than
/// camera.min_range, or with a non-finite coordinate, is skipped. One ray per point: no stride.
NodeView point_cloud_view(const World& region, const Pose& pose, const CameraConfig& camera, const PointCloud& cloud);

/// Back-projects every pixel with a return into a world-frame point cloud.
std::vector<Vec3> depth_to_points(const DepthImage& image, const Pose& pose, const CameraConfig& camera);

}  // namespace explore
