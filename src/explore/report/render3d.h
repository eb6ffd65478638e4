#pragma once
// Pictures of 3D episodes: the belief and the covered surface rendered from a fixed viewpoint (the
// paper's Fig. 3 e and f), with the camera path drawn in.
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "explore/belief.h"
#include "explore/episode/episode.h"
#include "explore/episode/instance.h"

namespace explore {

/// One column per snapshot; top row: voxels the belief holds occupied (p > occupied_above), shaded;
/// bottom row: the ground-truth object surface, covered voxels coloured, not yet covered ones grey.
/// Nodes are dots and the path so far a red polyline, all projected from the same viewpoint (PNG).
/// Outside voxels (the floor layer of generated worlds) are drawn as a pale blue-grey plane in both
/// rows; rays that hit nothing leave the white background. Does nothing if `snapshots` is empty.
/// Throws InputError if the instance is not 3D (no world, or dims != 3) or the PNG cannot be written
/// (naming the path); std::logic_error if a snapshot's probability vector does not match the grid.
void draw_snapshots_3d(const ProblemInstance& instance, const std::vector<Snapshot>& snapshots,
                       const std::string& title, const std::string& png_path,
                       double occupied_above = BeliefConfig{}.occupied_above);

/// Pixel layout of draw_snapshots_3d's image (exposed for tests and for callers that crop panels).
struct Snapshot3dLayout {
  int panel_width = 360;
  int panel_height = 300;
  int left = 26;    ///< left margin holding the rotated row labels
  int margin = 12;  ///< between columns and at the right edge
  int head = 58;    ///< title and column labels above the first row
  int gap = 8;      ///< between the two rows
  int foot = 26;    ///< coverage counts under the second row

  int image_width(std::size_t columns) const { return left + static_cast<int>(columns) * (panel_width + margin); }
  int image_height() const { return head + 2 * panel_height + gap + foot; }
  /// Top-left pixel of column `column`'s panel in row `row` (0 = belief, 1 = coverage).
  int panel_x(std::size_t column) const { return left + static_cast<int>(column) * (panel_width + margin); }
  int panel_y(int row) const { return head + row * (panel_height + gap); }
};

/// The fixed perspective viewpoint of draw_snapshots_3d: looking at `target` (the centre of the
/// objects' bounding box) from 45° above the horizon at azimuth −120° (from the −y side, a little
/// from −x, so +x runs to the right), vertical field of view 40°, far enough that the objects'
/// bounding box fills at most 85% of the panel and every node lies inside it.
struct ViewCamera3d {
  std::array<double, 3> eye{}, target{};
  std::array<double, 3> forward{}, right{}, up{};  ///< unit vectors, world frame
  double focal = 1.0;                              ///< pixels
  int width = 0, height = 0;                       ///< panel size, pixels

  /// Pixel position (u right, v down, panel coordinates; pixel (i, j) spans [i, i+1) × [j, j+1)) of a
  /// metric point; false if the point is not in front of the camera.
  bool project(double x, double y, double z, double& u, double& v) const;
  /// Unit world direction of the ray through panel position (u, v).
  std::array<double, 3> ray(double u, double v) const;
};

/// Bounding box (metres) of the instance's object voxels (object_cells; all Occupied voxels if that
/// is empty; the whole grid if there are none).
void object_bounds_3d(const ProblemInstance& instance, std::array<double, 3>& lo, std::array<double, 3>& hi);

/// The camera draw_snapshots_3d uses for `instance`, for a panel of width × height pixels.
ViewCamera3d snapshot_camera_3d(const ProblemInstance& instance, int width, int height);

}  // namespace explore
