#pragma once
// Frontier exploration, the baselines that robots run today: Yamauchi's nearest frontier (CIRA 1997)
// and the frontier cost of ROS's explore_lite (m-explore, frontier_search.cpp). Each finds frontiers
// on the robot's belief and then chooses among the same candidate nodes as every other policy: the
// feasible candidate nearest the frontier it would drive to.
#include <cstdint>
#include <string>
#include <vector>

#include "explore/belief.h"
#include "explore/policy/policy.h"

namespace explore {

/// Throws InputError naming PREFIX + the field when a setting is unusable.
void validate(const FrontierSettings& settings, const std::string& prefix);

/// One frontier: a group of unknown cells, each with a free face neighbour, connected through their
/// edges and corners (8 neighbours in 2D, 26 in 3D), found from free space the robot can reach.
struct Frontier {
  std::vector<std::uint32_t> cells;      ///< the unknown cells, in the order the search met them
  std::vector<std::uint32_t> free_side;  ///< the free cells beside them (Yamauchi's frontier cells)
  double centroid[3] = {0, 0, 0};        ///< mean of the cells' centres (metres; z = 0 in 2D)
  double min_distance = 0;               ///< straight-line metres from the robot to the nearest cell centre
  double closest[3] = {0, 0, 0};         ///< that nearest cell's centre
};

/// How the frontier policies read the belief, as a SLAM map reads its counts: a cell no measurement
/// has touched is unknown; a measured cell is free below the prior probability and occupied above it.
/// (The belief's own classes need several pass-throughs for "free", so one laser sweep would leave
/// most of a fan unknown, which no SLAM map does.)
enum class FrontierCell : std::uint8_t { Free, Unknown, Occupied };
FrontierCell frontier_class(const EvidenceGrid& belief, std::uint32_t cell);

/// explore_lite's search: a breadth-first search over free cells from the robot's cell (from the free
/// cell nearest it when that is not free), which starts a new frontier at each unknown face neighbour
/// not yet in one; frontiers smaller than `min_size` metres (cells × resolution) are dropped. Empty
/// when the robot is outside the grid or no free cell is known.
std::vector<Frontier> find_frontiers(const EvidenceGrid& belief, const Pose& robot, double min_size);

/// Yamauchi's nearest frontier: among the frontiers of find_frontiers, the free-side cell the robot
/// reaches first through known free space (8 or 26 neighbours, metres); false when there is none.
bool nearest_frontier_cell(const EvidenceGrid& belief, const Pose& robot, double min_size, std::uint32_t& cell,
                           double& distance);

/// frontier_nearest: drive to the nearest frontier (nearest_frontier_cell); the candidate chosen is the
/// feasible node nearest that cell in a straight line (ties: the lowest index). With no frontier left,
/// the feasible node of least travel cost.
class FrontierNearestPolicy : public Policy {
 public:
  explicit FrontierNearestPolicy(const FrontierSettings& settings) : settings_(settings) {}
  std::string name() const override { return "frontier_nearest"; }
  int select(const Episode& episode, const std::vector<int>& feasible, Rng& rng) override;
  std::string about() const override;

 private:
  FrontierSettings settings_;
};

/// frontier_cost: explore_lite's rule. Each frontier costs potential_scale · d · r − gain_scale · n · r,
/// with d its min_distance (metres), n its cell count and r the grid resolution (both terms scaled by r,
/// as explore_lite computes them); the candidate chosen is the feasible node nearest the cheapest
/// frontier's goal (frontier.goal: its centroid, or its cell closest to the robot) in a straight line
/// (ties: the lowest index). With no frontier left, the feasible
/// node of least travel cost.
class FrontierCostPolicy : public Policy {
 public:
  explicit FrontierCostPolicy(const FrontierSettings& settings) : settings_(settings) {}
  std::string name() const override { return "frontier_cost"; }
  int select(const Episode& episode, const std::vector<int>& feasible, Rng& rng) override;
  std::string about() const override;

 private:
  FrontierSettings settings_;
};

}  // namespace explore
