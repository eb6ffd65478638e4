#pragma once
// Candidate sensing nodes: poses in SE(2) sampled in free space (2D), or camera views in SE(3) around
// the scene (3D), or the frames of a real recording. sample_nodes() is the one entry point.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "explore/geometry.h"
#include "explore/grid.h"

namespace explore {

/// Where 3D views are drawn: on a ring around the scene, aimed at it (one object seen from around,
/// the paper's desks), or anywhere in the free space (a room or a site the robot moves through).
enum class ViewPlacement { Ring, FreeSpace };

/// How 3D views are drawn. The scene centre is the centre of the bounding box of the world's object
/// voxels; distances are horizontal, heights are above the lowest object voxel.
struct ViewSamplingConfig {
  ViewPlacement placement = ViewPlacement::Ring;  ///< views.placement: ring | free_space
  // ring
  double radius_min = 0.8;  ///< metres from the scene centre (horizontal)
  double radius_max = 2.0;
  double aim_jitter_deg = 15.0;  ///< heading and pitch deviate from looking at the centre by up to this
  // both
  double height_min = 0.4;  ///< metres above the bottom of the scene's objects
  double height_max = 1.8;
  // free_space: a position uniform over the grid within the height band, kept if every voxel within
  // `clearance` of it (a cube) is Free, looking in a uniform heading with a uniform pitch
  double clearance = 0.25;     ///< metres to the nearest object, wall or floor voxel
  double pitch_min_deg = -10;  ///< positive looks down
  double pitch_max_deg = 35;
};

const char* view_placement_name(ViewPlacement placement);

void validate(const ViewSamplingConfig& config, const std::string& prefix);

/// 2D: samples `count` nodes uniformly in free space (a uniformly chosen free cell, then a uniform point
/// inside it) with uniform headings in [-π, π). 3D: positions uniform in the annulus × height band of
/// `views` (kept if the voxel is free), aimed at the scene centre with uniform jitter; or, with
/// free_space placement, uniform over the free space with clearance (see ViewSamplingConfig). Real recordings:
/// `count` distinct frames drawn uniformly (or all frames if fewer), in recording order, node 0 drawn
/// uniformly among them. Node 0 is the start node: `start` if given (validated: it must lie inside the
/// world on a free cell, otherwise InputError naming the field "start"), else the first sampled node.
/// The same (world, count, seed, start) always gives the same nodes.
std::vector<Pose> sample_nodes(const World& world, int count, std::uint64_t seed,
                               const std::optional<Pose>& start = std::nullopt, const ViewSamplingConfig& views = {});

}  // namespace explore
