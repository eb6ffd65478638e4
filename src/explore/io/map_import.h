#pragma once
// Import of real occupancy maps: the ROS map_server convention (YAML + image) and bare PGM files.
#include <string>

#include "explore/grid.h"

namespace explore {

/// How image values become cell states, as in ROS map_server ("trinary" mode):
/// p = (255 − v) / 255 (or v / 255 when negate), occupied if p > occupied_thresh, free if
/// p < free_thresh, otherwise unknown, which becomes CellState::Outside (not part of the world).
struct MapThresholds {
  double occupied_thresh = 0.65;  ///< map_server default
  double free_thresh = 0.196;     ///< map_server default
  bool negate = false;
};

/// Reads a map_server YAML file (keys: image, resolution, origin [x, y, yaw], occupied_thresh,
/// free_thresh, negate; `mode` if present must be "trinary"). The image path is relative to the YAML
/// file. Only PGM images are supported. Throws InputError naming the file and field.
World load_map_yaml(const std::string& yaml_path);

/// Reads a bare PGM (P5 or P2, maxval ≤ 65535) with a user-given resolution; origin (0, 0).
World load_pgm_map(const std::string& pgm_path, double resolution, const MapThresholds& thresholds = {});

/// Loads either kind: a path ending in .yaml/.yml is read as map_server YAML, anything else as a PGM
/// with `resolution` (which must then be > 0).
World load_map(const std::string& path, double resolution);

/// Writes a world as a PGM (0 = occupied, 254 = free, 205 = outside) plus map_server YAML.
void save_map_yaml(const World& world, const std::string& yaml_path);

}  // namespace explore
