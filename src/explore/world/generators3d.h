#pragma once
// Seeded generators of synthetic 3D worlds (voxel ground truth). The lowest voxel layer is the floor:
// it is Outside (rays stop there, it is not an object), so coverage counts the objects' surfaces only.
// Sizes are in metres, angles in degrees; docs/WORLDS3D-GENERATORS.md lists every parameter and how each
// scene is built. A scene is built from primitives (oriented boxes, cylinders/frusta, ellipsoids) that
// are rasterised by testing voxel centres; parts thinner than a voxel are widened to one voxel, so no
// part of an object ever vanishes.
#include <string>
#include <vector>

#include "explore/core/rng.h"
#include "explore/world/grid.h"

namespace explore {

/// A desk with a monitor, keyboard, lamp, books, mugs and other clutter, and a chair, on a floor
/// (like the paper's Gazebo office desks). The scene's bounding box is centred on the grid.
struct OfficeDeskConfig {
  double desk_width_min = 1.2, desk_width_max = 1.8;     ///< metres along the desk's long side
  double desk_depth_min = 0.6, desk_depth_max = 0.9;     ///< metres, front to back
  double desk_height_min = 0.70, desk_height_max = 0.78; ///< height of the desk top above the floor
  double monitor_width_min = 0.45, monitor_width_max = 0.70;   ///< screen width
  double monitor_height_min = 0.28, monitor_height_max = 0.42; ///< screen height
  double dual_monitor_probability = 0.25;  ///< two screens side by side (when the desk is wide enough)
  double lamp_probability = 0.8;           ///< an articulated desk lamp at a back corner
  double chair_probability = 0.9;          ///< a chair in front of the desk
  int clutter_min = 3, clutter_max = 10;   ///< small objects on the desk: mugs, books, bottles, ...
  int floor_clutter_min = 0, floor_clutter_max = 2;  ///< bins, PC towers, cartons next to / under the desk
  double offset_max = 0.1;  ///< the scene centre is shifted from the grid centre by up to this (x and y)
};

/// One ladder-like structure of random shape: dense, concentrated information.
struct LadderConfig {
  double height_min = 1.2, height_max = 2.2;  ///< metres, floor to the top of the ladder
  double width_min = 0.35, width_max = 0.6;   ///< distance between the rails at the feet
  double taper_max = 0.25;                    ///< top width = width · (1 − U(0, taper_max))
  int rungs_min = 4, rungs_max = 10;          ///< rungs (or steps) of the climbing section
  double tilt_min_deg = 0.0, tilt_max_deg = 20.0;     ///< lean from vertical of a straight ladder
  double a_frame_probability = 0.4;                   ///< a free-standing A-frame step ladder instead
  double spread_min_deg = 8.0, spread_max_deg = 16.0; ///< each A-frame side's angle from vertical
  double extension_probability = 0.25;  ///< a straight ladder is a two-section extension ladder
  double flat_step_probability = 0.5;   ///< flat steps instead of round rungs
  double rail_depth_min = 0.05, rail_depth_max = 0.09;  ///< rail cross-section across the ladder plane
  double offset_max = 0.1;  ///< the ladder centre is shifted from the grid centre by up to this
};

/// Sparse objects (pallets, pipes, barrels, block piles, heaps, cable reels, a wall) spread over a wide
/// area without touching each other.
struct ConstructionSiteConfig {
  int objects_min = 8, objects_max = 20;  ///< objects drawn (the wall counts as one); some may not fit
  double wall_probability = 0.7;          ///< one of the objects is a short brick wall
  double margin = 0.5;                    ///< metres from the grid's border to any object
  double spacing = 0.4;                   ///< minimum gap between two objects' footprint circles
  int pallet_stack_max = 4;               ///< pallets per stack in [1, pallet_stack_max]
  double pipe_radius_min = 0.08, pipe_radius_max = 0.3;
  double pipe_length_min = 2.0, pipe_length_max = 4.0;
  double wall_length_min = 1.5, wall_length_max = 3.5;
  double wall_height_min = 1.0, wall_height_max = 2.2;
};

struct Generator3DParams {
  OfficeDeskConfig office_desk;
  LadderConfig ladder;
  ConstructionSiteConfig construction_site;
  /// Keep only the objects' surface voxels: a solid part's interior voxels (all six face neighbours
  /// Occupied, Outside or beyond the grid) become Free. No ray can reach them, so they could never be
  /// covered; the paper's worlds are surface models. Config key world.surface_only.
  bool surface_only = true;
};

/// Default grid of a 3D generator: cells along x, y, z and metres per voxel.
struct GridDefaults {
  int width = 0, height = 0, depth = 0;
  double resolution = 0.0;
};

/// The 3D generator names: office_desk, ladder, construction_site.
const std::vector<std::string>& generator_3d_names();
bool is_generator_3d(const std::string& name);
/// office_desk 120 x 120 x 60 and ladder 120 x 120 x 65 at 0.04 m (4.8 m square, so that views up to 2 m
/// from the scene stay inside); construction_site 120 x 120 x 30 at 0.1 m. Throws InputError for an
/// unknown name.
GridDefaults default_grid_3d(const std::string& name);

/// Fills world.cells for `name`; world.geometry is already set (dims 3, origin 0, sizes from the
/// config). Every random choice comes from `rng`. Throws InputError for an unknown name, a geometry that
/// is not 3D, or a grid too small for the scene (naming world.width/height/depth).
void generate_world_3d(const std::string& name, const Generator3DParams& params, World& world, Rng& rng);

/// Throws InputError naming the field, e.g. "world.office_desk.clutter_min: ...".
void validate(const Generator3DParams& params, const std::string& prefix);

}  // namespace explore
