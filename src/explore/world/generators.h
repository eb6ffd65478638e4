#pragma once
// Seeded generators of synthetic 2D worlds (the paper's datasets). Lengths are fractions of the map's
// shorter side ("_frac") so that a generator looks the same at any map size; see docs/CONFIG.md.
#include <cstdint>
#include <string>
#include <vector>

#include "explore/world/generators3d.h"
#include "explore/world/grid.h"

namespace explore {

/// A pair of parallel segments under a random affine transform: concentrated information.
struct ParallelLinesConfig {
  double length_min_frac = 0.3, length_max_frac = 0.6;  ///< segment length before scaling
  double gap_min_frac = 0.04, gap_max_frac = 0.12;      ///< distance between the two segments
  double scale_min = 0.7, scale_max = 1.3;              ///< isotropic scale
  double shear_max = 0.5;                               ///< shear factor drawn in [-shear_max, shear_max]
  double thickness = 1.0;                               ///< line thickness in metres (at least one cell)
};

/// Rectangular blocks placed at random in a band along the map border: distributed information.
struct PeripheryBlocksConfig {
  int count_min = 6, count_max = 12;
  double size_min_frac = 0.03, size_max_frac = 0.10;  ///< side length of a block
  double band_frac = 0.2;                             ///< block centres lie within this distance of the border
};

/// Disks whose centres follow a homogeneous spatial Poisson process.
struct PoissonDisksConfig {
  double density = 1.0;  ///< expected number of disk centres per 10,000 m² (100 m × 100 m)
  double radius_min_frac = 0.01, radius_max_frac = 0.03;
};

/// Random rectangles of varied sizes, some axis-aligned and some rotated.
struct BlockWorldConfig {
  int count_min = 10, count_max = 25;
  double size_min_frac = 0.02, size_max_frac = 0.10;
  double rotated_fraction = 0.5;  ///< probability that a block gets a random rotation
};

struct GeneratorConfig {
  std::string name = "parallel_lines";  ///< one of generator_names()
  int width = 500;                      ///< cells (3D generators: default_grid_3d(name))
  int height = 500;                     ///< cells
  int depth = 1;                        ///< voxel layers (1 for the 2D generators)
  double resolution = 1.0;              ///< metres per cell
  ParallelLinesConfig parallel_lines;
  PeripheryBlocksConfig periphery_blocks;
  PoissonDisksConfig poisson_disks;
  BlockWorldConfig block_world;
  Generator3DParams params_3d;          ///< office_desk, ladder, construction_site

  bool volumetric() const { return is_generator_3d(name); }
};

/// The 2D generators, then the 3D ones (generator_3d_names()).
const std::vector<std::string>& generator_names();

/// Generates one world; the same (config, seed) always gives the same grid. Throws InputError for an
/// unknown generator name or invalid parameters. A generated world is never empty: if a draw leaves no
/// object cell (e.g. a Poisson draw of zero disks) the generator redraws with a derived seed.
World generate_world(const GeneratorConfig& config, std::uint64_t seed);

/// Checks parameter ranges; throws InputError naming the field (prefix e.g. "world.").
void validate(const GeneratorConfig& config, const std::string& prefix);

}  // namespace explore
