#pragma once
// Candidate sensing nodes: poses in SE(2) sampled in free space.
#include <cstdint>
#include <optional>
#include <vector>

#include "explore/world/grid.h"

namespace explore {

struct Pose2D {
  double x = 0.0, y = 0.0;  ///< metres, world frame
  double heading = 0.0;     ///< radians, counter-clockwise from +x
};

/// Samples `count` nodes uniformly in free space (a uniformly chosen free cell, then a uniform point
/// inside it) with uniform headings in [-π, π). Node 0 is the start node: `start` if given (validated:
/// it must lie inside the map on a free cell, otherwise InputError naming the field "start"), else the
/// first sampled node. The same (world, count, seed, start) always gives the same nodes.
std::vector<Pose2D> sample_nodes(const World2D& world, int count, std::uint64_t seed,
                                 const std::optional<Pose2D>& start = std::nullopt);

/// Euclidean distance between the positions of two poses.
double distance(const Pose2D& a, const Pose2D& b);

}  // namespace explore
