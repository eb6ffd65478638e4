#pragma once
// Geometry shared by every layer: π, 3-vectors, sensing poses and their rotations. Frames in names
// follow R_W_B (rotation taking body-frame vectors into the world frame).
#include <array>

namespace explore {

constexpr double kPi = 3.14159265358979323846;

using Vec3 = std::array<double, 3>;

/// A sensing pose. Body frame: x forward (the sensor's optical axis), y left, z up. Orientation is
/// R = Rz(heading) · Ry(pitch) · Rx(roll); positive pitch tilts the sensor down. In 2D, z, pitch and
/// roll are 0. Field order keeps the 2D form Pose{x, y, heading}.
struct Pose {
  double x = 0.0, y = 0.0;  ///< metres, world frame
  double heading = 0.0;     ///< yaw, radians, counter-clockwise from +x
  double z = 0.0;           ///< metres, world frame (up)
  double pitch = 0.0;       ///< radians, positive looks down
  double roll = 0.0;        ///< radians
  int frame = -1;           ///< index of the recorded frame this node is (real sequences), else -1
};

/// R_W_B of the pose: rotates body-frame vectors into the world frame (row-major 3 x 3).
std::array<double, 9> pose_rotation(const Pose& pose);

/// Euclidean distance between the positions of two poses. Symmetric bit for bit (it depends on |dx|,
/// |dy|, |dz| only), which the oracle's route search relies on.
double distance(const Pose& a, const Pose& b);

}  // namespace explore
