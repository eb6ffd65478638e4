#pragma once
// Pictures drawn with Cairo: reward curves with confidence bands and belief snapshots with the path.
#include <string>
#include <vector>

#include "explore/core/stats.h"
#include "explore/episode/episode.h"
#include "explore/world/geodesic.h"
#include "explore/grid.h"

namespace explore {

struct Curve {
  std::string name;
  std::vector<MeanCI> per_step;  ///< cumulative reward after steps 1..T
};

/// Line plot of mean cumulative reward per step with shaded 95% CI bands and a legend (PNG).
void draw_curves(const std::vector<Curve>& curves, const std::string& title, const std::string& png_path);

/// One panel per snapshot: the evidence grid (black = occupied, white = free, grey = unknown), true
/// objects outlined in orange, candidate nodes as dots, the path so far in red (PNG), drawn as the robot
/// drives it: straight segments, with geodesic travel the cell route of each step, and with travel.known:
/// belief the routes the snapshot holds (Snapshot::routes).
void draw_snapshots(const World& world, const std::vector<Pose>& nodes, const std::vector<Snapshot>& snapshots,
                    const std::string& title, const std::string& png_path, TravelCost travel = TravelCost::Euclidean);

/// 2D ground-truth worlds side by side at one scale (metres per pixel), each titled, with a 10 m scale
/// bar: free white, objects black, Outside pale blue (PNG). `panel` is the longest world's side in pixels.
void draw_worlds(const std::vector<const World*>& worlds, const std::vector<std::string>& titles,
                 const std::string& png_path, double panel = 420);

/// Stable colour of a policy in every picture.
void policy_colour(const std::string& name, double& r, double& g, double& b);

}  // namespace explore
