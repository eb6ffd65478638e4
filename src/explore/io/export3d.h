#pragma once
// Export of 3D results for standard viewers: the belief as an OctoMap (.bt, for octovis or RViz) and
// voxel sets (ground truth, covered surface) as PLY point clouds (MeshLab, CloudCompare, Open3D).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "explore/belief.h"
#include "explore/grid.h"

namespace explore {

/// Writes the belief's measured voxels (those whose probability differs from the prior) into an
/// OcTree at the grid's resolution, each with its log-odds: path ending .bt → OctoMap's binary format
/// (occupied / free per voxel, thresholded at 0.5), .ot → the full tree with the log-odds. Each voxel
/// goes into the OctoMap cell holding its centre. Written atomically. Throws InputError naming the
/// path for a 2D belief, another extension, a grid beyond OctoMap's key range or an unwritable path.
void save_belief_octomap(const EvidenceGrid& belief, const std::string& path);

/// Writes voxel centres as a binary little-endian PLY point cloud (float x y z, uchar red green blue),
/// one colour per voxel (rgb 0..255) or, with `colours` empty, grey. Written atomically. Throws
/// std::invalid_argument if colours.size() is neither 0 nor cells.size() or a cell is outside `g`,
/// InputError naming the path if it cannot be written.
void save_voxels_ply(const GridGeometry& g, const std::vector<std::uint32_t>& cells,
                     const std::vector<std::array<std::uint8_t, 3>>& colours, const std::string& path);

}  // namespace explore
