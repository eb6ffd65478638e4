#pragma once
// Real RGB-D recordings in the TUM RGB-D benchmark format (Sturm et al., IROS 2012), turned into a
// world and a pool of nodes: the paper's way of evaluating on real data. See docs/TUM.md.
#include <cstddef>
#include <string>
#include <vector>

#include "explore/sensor/camera.h"
#include "explore/sensor/recording.h"
#include "explore/grid.h"
#include "explore/views.h"

namespace explore {

/// The Freiburg 1 intrinsics of the TUM RGB-D benchmark, with the default camera's ranges and stride.
CameraConfig freiburg1_camera();

/// How a TUM sequence becomes a world (the world.* keys next to world.tum; see docs/TUM.md).
struct TumConfig {
  /// Intrinsics of the recording; defaults: the Freiburg 1 Kinect (fx 517.3, fy 516.5, cx 318.6,
  /// cy 255.3, 640 × 480). Stride and ranges come from the run's sensor.camera.
  CameraConfig camera = freiburg1_camera();
  double depth_scale = 5000.0;        ///< depth PNG value per metre (TUM: 5000)
  double max_time_difference = 0.02;  ///< seconds: depth / rgb / ground-truth association tolerance
  int frame_step = 1;                 ///< keep every frame_step-th associated frame as a node
  double resolution = 0.04;           ///< metres per voxel of the fused world
  double margin = 0.5;                ///< free space added around points and camera positions, metres
  /// Interpolate the ground-truth pose (position linearly, orientation by slerp) between the two stamps
  /// around a depth stamp when both lie within max_time_difference; otherwise (or if false) the nearest.
  bool interpolate = true;
  std::size_t max_voxels = 60'000'000;  ///< refuse larger fused grids (memory guard)
  int threads = 0;                      ///< image decoding threads (0 = all cores)
};

/// Throws InputError naming the field (prefix e.g. "world.", giving world.resolution, world.camera.fx, ...); also
/// validates the camera.
void validate(const TumConfig& config, const std::string& prefix);

/// A TUM ground-truth pose: the optical centre's position in the world and the unit quaternion
/// (qx, qy, qz, qw) rotating the camera's optical frame (z forward, x right, y down) into the world.
struct TumPose {
  double tx = 0.0, ty = 0.0, tz = 0.0;
  double qx = 0.0, qy = 0.0, qz = 0.0, qw = 1.0;
};

/// Our pose of a TUM pose: R_world_body = R_world_optical · R_optical_body, as ZYX Euler angles
/// (heading, pitch, roll) of Pose; frame = -1. The quaternion must be unit (normalised here).
Pose pose_from_tum(const TumPose& tum);

/// Inverse of pose_from_tum (quaternion with qw ≥ 0).
TumPose tum_from_pose(const Pose& pose);

/// Reads a TUM RGB-D sequence directory (rgb.txt, depth.txt, groundtruth.txt; 16-bit depth PNGs):
/// associates depth, rgb and ground truth by timestamp, fuses all associated frames' points into the
/// world's object voxels, and keeps each kept frame's pose in world.frame_poses and its subsampled
/// depth in world.recording. Throws
/// InputError naming the file and line for anything malformed or missing.
World load_tum_sequence(const std::string& dir, const TumConfig& config);

/// Writes a TUM-format sequence rendered from `world` at `poses` (depth PNGs, rgb PNGs, the three
/// index files), timestamps start_time + i / 30 s: for tests and for exporting simulated runs.
/// Ground-truth stamps are 3 ms and rgb stamps 1 ms after the depth stamps (as in real recordings,
/// the streams are not synchronous). Depth beyond 65535 / depth_scale metres is written as 0.
void write_tum_sequence(const std::string& dir, const World& world, const std::vector<Pose>& poses,
                        const CameraConfig& camera, double depth_scale = 5000.0, double start_time = 1305031102.0);

}  // namespace explore
