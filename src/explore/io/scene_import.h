#pragma once
// Real 3D data as ground truth: triangle meshes (PLY, OBJ, STL), point clouds (PLY, PCD including
// binary_compressed) and OctoMap files (.bt, .ot), voxelised into a World. See docs/WORLDS3D-IMPORT.md.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "explore/grid.h"

namespace explore {

struct SceneImportConfig {
  double resolution = 0.04;  ///< metres per voxel (world.resolution)
  /// Which direction of the file points up (world.up): +x, -x, +y, -y, +z, -z; a direction "x y z"
  /// (e.g. a table normal); or "auto": the normal of the dominant plane (table, floor) of the data.
  std::string up = "+z";
  double margin = 2.0;  ///< free space added around the objects' bounding box, metres (world.margin)
  /// Metres per unit of the file (world.scale: a factor, or mm, cm, m; parse_scene_scale). Applied to
  /// every coordinate (and an octree's leaf sizes) as the file is read, before levelling and voxelisation.
  double scale = 1.0;
  std::size_t max_voxels = 60'000'000;  ///< larger grids are refused (InputError), not allocated
};

void validate(const SceneImportConfig& config, const std::string& prefix);

/// "m" → 1, "cm" → 0.01, "mm" → 0.001, or a positive finite number; throws InputError naming `field`.
double parse_scene_scale(const std::string& text, const std::string& field);

/// What load_scene found in a file (for logs and tests).
struct SceneInfo {
  std::string kind;             ///< "mesh", "points" or "octree"
  std::size_t elements = 0;     ///< triangles, finite points, or occupied leaves that were voxelised
  std::size_t dropped = 0;      ///< non-finite points, or triangles with a non-finite vertex, ignored
  std::array<double, 3> min{};  ///< objects' bounding box in the world frame (after the up rotation), metres
  std::array<double, 3> max{};
  std::size_t occupied = 0;     ///< voxels set Occupied
  std::array<double, 3> up{};   ///< the up direction used, unit vector in the file's frame
  double plane_fraction = 0.0;  ///< up = "auto": share of the points on the levelled plane
};

/// Loads and voxelises one file, chosen by extension (.ply: mesh if it has faces, else points; .obj,
/// .stl: mesh; .pcd: points; .bt, .ot: OctoMap occupied leaves). A mesh sets every voxel a triangle
/// touches; a cloud every voxel holding a point; an octree every voxel inside an occupied leaf. The
/// grid spans the objects plus `margin` on every side. Throws InputError naming the file for a
/// missing, unreadable or empty file, or a grid above max_voxels.
World load_scene(const std::string& path, const SceneImportConfig& config);
/// As above, and reports what was read.
World load_scene(const std::string& path, const SceneImportConfig& config, SceneInfo& info);

/// The rotation load_scene applies: maps the file's `up` axis to +z (a proper rotation, det +1):
///   +z: (x, y, z) → ( x,  y,  z)   identity
///   -z: (x, y, z) → ( x, -y, -z)   180° about x
///   +y: (x, y, z) → ( x, -z,  y)   +90° about x
///   -y: (x, y, z) → ( x,  z, -y)   −90° about x
///   +x: (x, y, z) → (-z,  y,  x)   −90° about y
///   -x: (x, y, z) → ( z,  y, -x)   +90° about y
/// A direction "x y z" uses the minimal rotation taking it to +z (Rodrigues; the six axes are its
/// special cases). Throws InputError for "auto" (it depends on the data) or anything else.
std::array<double, 3> rotate_up(const std::string& up, const std::array<double, 3>& p);

/// Voxels of `g` that a triangle mesh touches (exact triangle / box overlap test), ascending indices.
/// Boxes are closed: a triangle touching a voxel's face, edge or corner touches the voxel. Vertices are
/// in the metric frame of `g`; triangles with a non-finite vertex are ignored; an index out of range
/// throws InputError.
std::vector<std::uint32_t> voxelise_triangles(const GridGeometry& g, const std::vector<std::array<double, 3>>& vertices,
                                              const std::vector<std::array<int, 3>>& triangles);

}  // namespace explore
