#pragma once
// explore::Planner, the online next-best-view API: a belief that grows from the robot's own scans (or is
// set from a map built elsewhere), a set of candidate views, and the question "where next?", answered
// by any policy of the registry: the heuristics, random, the frontier baselines, or a learned model
// (explore:MODEL_FILE, with PlannerConfig::policy_plugins). The Planner is in explore::core
// (libexplore_core.so, no heavy dependency); from_config_file is in the full library (explore::explore).
//
//   explore::Planner planner = explore::Planner::from_config_file("configs/real2d_maps.yaml");
//   planner.integrate(scan, pose);                       // every scan the robot takes
//   planner.sample_candidates(300, 7);                   // in the space known to be free
//   explore::ViewChoice next = planner.next_view(pose, budget_left, steps_left);
//
// Travel is measured in straight lines, or with episode.travel_known = Belief planned as geodesic routes
// on the planner's own belief (next_view returns the route it priced). The clairvoyant policies
// (greedy, the oracles) need the ground truth and are refused here; evaluate them offline with
// explore::run_evaluation (explore/evaluation.h). Cost of next_view: one fused walk of the registered
// metrics over every candidate's rays (the same walk as one step of `explore eval`), plus the policy's
// own work (a learned policy: one prediction per feasible candidate), plus with belief travel one
// search of the belief up to the budget left.
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "explore/belief.h"
#include "explore/geometry.h"
#include "explore/episode_config.h"
#include "explore/error.h"
#include "explore/sensors.h"
#include "explore/grid.h"
#include "explore/policy_plugin.h"

namespace explore {

/// A map built elsewhere, in ROS nav_msgs/OccupancyGrid semantics: `data` is row-major with row 0 at
/// the smallest y (as ROS stores it), each cell −1 (unknown) or an occupancy from 0 to 100 percent.
/// The map's origin is the lower-left corner of cell (0, 0); a rotated map origin is not supported.
struct OccupancyGridMap {
  int width = 0, height = 0;
  double resolution = 0.05;  ///< metres per cell
  double origin_x = 0.0, origin_y = 0.0;
  std::vector<std::int8_t> data;
};

/// Everything a Planner needs, typed. from_config_file() fills it from the same YAML as the CLI.
struct PlannerConfig {
  /// The belief's grid: 2D (dims = 2, seen by sensor.laser) or 3D voxels (dims = 3, sensor.camera).
  GridGeometry grid;
  /// Empty, or one byte per grid cell, 1 where the cell is not part of the world (a SLAM map's unknown
  /// region outside the building): rays stop there, as they do in `explore eval` on that map.
  std::vector<std::uint8_t> outside;
  SensorConfig sensor;  ///< the robot's sensor (laser in 2D, depth camera in 3D)
  /// The total budget B, the horizon T, the belief's update model and what travel is planned on
  /// (episode.travel_known). The learned policy's features are scaled by B and T, so they must be the
  /// values the model was trained for. travel_known: Truth measures travel in straight lines (the
  /// planner has no floor plan); Belief plans geodesic routes on the planner's own belief, through every
  /// cell it does not hold occupied (free or unknown), for feasibility, the heuristics' distance term and
  /// the learned features, as `explore eval` with travel.known: belief does; every candidate and the
  /// current pose must then lie inside the grid.
  EpisodeConfig episode;
  /// a heuristic, random, a frontier baseline, or a name of a plugin's family (explore:MODEL_FILE with
  /// learned_policies(), callback:NAME with callback_policies())
  std::string policy = "average_entropy";
  /// Families of policies beyond the built-in ones (explore/policy_plugin.h); empty in explore::core.
  /// from_config_file gives learned_policies() and callback_policies().
  std::vector<std::shared_ptr<const PolicyPlugin>> policy_plugins;
  double lambda = 0.1;     ///< the heuristics' distance weight λ (docs/CONFIG.md)
  std::uint64_t seed = 1;  ///< the random policy's draws
  /// Threads that cast the candidates' views (set_candidates, sample_candidates, a re-basing
  /// set_belief) and evaluate their gains (next_view), one candidate per unit; 0 = every core. Each
  /// candidate's result is computed alone, so every answer is the same for any count.
  /// from_config_file takes the config's `threads` (default 0).
  int threads = 1;
};

/// The answer of Planner::next_view. Per-candidate vectors have one entry per candidate, in the
/// order they were given.
struct ViewChoice {
  int index = -1;  ///< the chosen candidate; −1 when none is feasible (the episode is over)
  Pose pose;       ///< its pose
  /// The route planned from the current pose to `pose` (Episode::planned_route): with belief travel the
  /// current pose, the centres of the cells of a shortest route on the belief, then `pose`; with
  /// straight-line travel {current pose, pose}. Empty when index is −1. Its length is what the budget
  /// was priced with; the robot's navigation stack may drive another way.
  std::vector<Pose> route;
  std::string policy;
  std::vector<std::uint8_t> feasible;  ///< 1: not visited and reachable within the budget left
  /// The policy's score (higher is better: the heuristics' IG share − λ · distance share, a learned
  /// model's predicted Q); NaN for infeasible candidates and for policies that do not score (random).
  std::vector<double> scores;
  /// Per candidate, every registered information-gain metric on the current belief, in the order of
  /// explore::metric_names() (entry k is named metric_names()[k]): Isler et al.'s six (average_entropy,
  /// occlusion_aware, unobserved_voxel, rear_side_voxel, rear_side_entropy, proximity_count), then unknown_count.
  std::vector<std::vector<double>> metrics;
};

/// The names of the information-gain metrics ViewChoice::metrics reports, in its order. A plain list,
/// so that a build with another metric registered changes the values, not the type.
std::vector<std::string> metric_names();

class Planner {
 public:
  /// Validates the configuration; throws InputError naming the field (policy names included: a model
  /// file that cannot be read is refused here, not at the first next_view).
  explicit Planner(PlannerConfig config);
  /// In the full library (explore::explore), not in explore::core.
  /// Reads a configuration file with the CLI's rules (unknown keys refused, `overrides` as --set
  /// KEY=VALUE). The grid and its outside cells are those of the config's first world (a map file or
  /// a generated world; its objects are not used); sensor, belief, budget, horizon and lambda as for
  /// `explore eval`. The policy is `planner.policy` (default: the first entry of `policies`) and the
  /// random policy's seed is `seed`; policy_plugins are learned_policies() and callback_policies().
  static Planner from_config_file(const std::string& path, const std::vector<std::string>& overrides = {});
  ~Planner();
  Planner(Planner&&) noexcept;
  Planner& operator=(Planner&&) noexcept;

  /// Integrates a 2D laser scan taken at `sensor_pose` (laser_scan_view: rays to sensor.range, the
  /// returned point's cell hit). Cost: O(cells along the rays).
  void integrate(const LaserScan& scan, const Pose& sensor_pose);
  /// Integrates a depth image of the configured camera taken at `sensor_pose` (3D grids).
  void integrate(const DepthImage& depth, const Pose& sensor_pose);
  /// Integrates a point cloud in the sensor's body frame taken at `sensor_pose` (3D grids;
  /// point_cloud_view: free to each point, its voxel hit, sensor.camera's min_range and max_range).
  /// Cost: O(voxels along the points' rays).
  void integrate(const PointCloud& cloud, const Pose& sensor_pose);
  /// Replaces the belief by a map built elsewhere: unknown cells get the prior, the others their
  /// occupancy (clamped to [belief.clamp_min, belief.clamp_max]). A map of another size, resolution
  /// or origin re-bases the planner on the map's grid (candidates are kept, their views recomputed);
  /// that is refused when the planner has outside cells, which belong to its own grid. Proximity Count
  /// sees no surfaces in such a map (it needs the rays that observed them).
  void set_belief(const OccupancyGridMap& map);

  /// Sets the candidate views (any number ≥ 1) and forgets which were visited. Cost: one ray cast per
  /// candidate.
  void set_candidates(std::vector<Pose> poses);
  /// Draws `count` candidates in the belief's known free space (2D: uniform over free cells, uniform
  /// heading; 3D: around the occupied voxels as views.* samples them), from `seed`; returns them.
  /// Throws InputError when the belief has no known free cell.
  const std::vector<Pose>& sample_candidates(int count, std::uint64_t seed);
  /// Marks a candidate visited (never chosen again), e.g. the one the robot starts at, or, with
  /// `visited` false, not visited again (a choice that was only asked for). next_view marks the
  /// candidate it returns.
  void mark_visited(int index, bool visited = true);

  /// Chooses the next view from `current_pose`. `budget_left` is B minus the distance travelled and
  /// `steps_left` the sensing steps left (1 … T): the policy sees the state step T − steps_left with
  /// B − budget_left travelled. With an unbounded budget pass budget_left = +inf and the distance
  /// travelled as `travelled` (0 when left out); with a finite budget `travelled`, if given, must equal
  /// B − budget_left. The chosen candidate is marked visited.
  ViewChoice next_view(const Pose& current_pose, double budget_left, int steps_left, double travelled = -1.0);

  /// The belief (read only). Its cells stay in place while it is updated (integrate, next_view, a
  /// set_belief of the same grid); a set_belief that re-bases the planner makes a new grid.
  const EvidenceGrid& belief() const;
  /// Keeps the current grid's memory alive while held, also past a re-basing set_belief: what a
  /// zero-copy view of belief().cells() holds on to (the Python module's Planner.belief()).
  std::shared_ptr<const void> belief_handle() const;
  const std::vector<Pose>& candidates() const;
  const std::vector<std::uint8_t>& visited() const;
  const PlannerConfig& config() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace explore
