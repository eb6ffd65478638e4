#include "explore/geometry.h"

#include <cmath>

namespace explore {

std::array<double, 9> pose_rotation(const Pose& p) {
  const double cy = std::cos(p.heading), sy = std::sin(p.heading);
  const double cp = std::cos(p.pitch), sp = std::sin(p.pitch);
  const double cr = std::cos(p.roll), sr = std::sin(p.roll);
  // Rz(heading) · Ry(pitch) · Rx(roll)
  return {cy * cp,
          cy * sp * sr - sy * cr,
          cy * sp * cr + sy * sr,
          sy * cp,
          sy * sp * sr + cy * cr,
          sy * sp * cr - cy * sr,
          -sp,
          cp * sr,
          cp * cr};
}

double distance(const Pose& a, const Pose& b) {
  const double dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
  if (dz == 0) return std::hypot(dx, dy);  // bit-identical to the 2D distance results were recorded with
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

}  // namespace explore
