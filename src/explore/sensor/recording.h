#pragma once
// What a real recording adds to a world: the depth its camera measured at each recorded frame, which
// becomes that node's measurement instead of a ray cast (sensor.cpp). Loaders live a layer up
// (io/tum_sequence.h); the frames' poses are World::frame_poses.
#include <cstddef>
#include <string>
#include <vector>

#include "explore/sensor/camera.h"

namespace explore {

/// One recorded depth frame, kept at the camera's ray subsampling. Its ground-truth pose is
/// World::frame_poses[f] (the node of frame f).
struct RecordedFrame {
  double timestamp = 0.0;        ///< of the depth image (seconds)
  std::vector<float> ray_depth;  ///< z-depth (metres, 0 = no return) at each subsampled ray's pixel
  std::string depth_file;        ///< the depth image, as listed in depth.txt (relative to the sequence)
  bool interpolated = false;     ///< pose interpolated between two ground-truth stamps (else the nearest)
};

/// How the depth frames of a sequence were matched to ground truth and rgb (io/tum_sequence.h).
struct TumAssociation {
  std::size_t depth_frames = 0;         ///< data lines in depth.txt
  std::size_t without_groundtruth = 0;  ///< dropped: no ground-truth stamp within max_time_difference
  std::size_t without_rgb = 0;          ///< dropped: ground truth found, but no rgb stamp within tolerance
  std::size_t associated = 0;           ///< depth_frames − both drops
  std::size_t interpolated = 0;         ///< of the associated frames, poses interpolated (slerp)
  std::size_t kept = 0;                 ///< associated frames kept at frame_step (the frames below)
};

struct RecordedSequence {
  std::string source;   ///< the sequence directory
  CameraConfig camera;  ///< intrinsics and range of the recording's camera, and the ray stride
  std::vector<RecordedFrame> frames;
  TumAssociation association;    ///< counts of the depth frames read, dropped and kept
  std::size_t fused_points = 0;  ///< depth pixels (within the camera's range) fused into the world
};

}  // namespace explore
