#pragma once
// Simulated depth camera (pinhole model) for 3D worlds: ray geometry, depth images and point clouds.
#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "explore/sensor/node_view.h"
#include "explore/sensors.h"
#include "explore/grid.h"
#include "explore/views.h"

namespace explore {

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

/// The view a real depth image taken at `pose` gives (the `stride` pixels of each ray, as
/// compute_recorded_view reads them), in a `region` whose Occupied voxels are ignored: each returned
/// point's voxel is hit, the voxels before it are seen free, and a pixel without a return (0, NaN, or
/// outside [min_range, max_range]) marks nothing. Throws InputError ("depth: ...") when the image is not
/// the camera's size.
NodeView depth_image_view(const World& region, const Pose& pose, const CameraConfig& camera, const DepthImage& image);

/// The view a point cloud taken at `pose` gives, in a `region` whose Occupied voxels are ignored: each
/// point's ray is seen free up to the point, whose voxel is hit. A point beyond camera.max_range clears
/// its ray to max_range and hits nothing (the space there was seen empty); a point nearer than
/// camera.min_range, or with a non-finite coordinate, is skipped. One ray per point: no stride.
NodeView point_cloud_view(const World& region, const Pose& pose, const CameraConfig& camera, const PointCloud& cloud);

}  // namespace explore
