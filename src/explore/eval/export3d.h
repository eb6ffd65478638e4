#pragma once
// Export of 3D results for standard viewers: the belief as an OctoMap (.bt, for octovis or RViz) and
// voxel sets (ground truth, covered surface) as PLY point clouds (MeshLab, CloudCompare, Open3D).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "explore/belief/evidence_grid.h"
#include "explore/world/grid.h"

namespace explore {

/// Writes the belief's measured voxels (those whose probability differs from the prior) into an
/// OcTree at the grid's resolution, as OctoMap's binary .bt (occupied / free per voxel).
void save_belief_octomap(const EvidenceGrid& belief, const std::string& path);

/// Writes voxel centres as a PLY point cloud with one colour per point (rgb 0..255).
void save_voxels_ply(const GridGeometry& g, const std::vector<std::uint32_t>& cells,
                     const std::vector<std::array<std::uint8_t, 3>>& colours, const std::string& path);

}  // namespace explore
