#pragma once
// What an episode runs under: the budget B, the horizon T, the belief's update model and what travel is
// planned on. Apart from episode.h so that the public planner header needs neither the episode runner
// nor the information-gain code.
#include "explore/belief.h"
#include "explore/travel_mode.h"

namespace explore {

struct EpisodeConfig {
  double budget = 2500.0;  ///< B: maximum path length (metres), measured as the instance's travel cost says
  int horizon = 30;        ///< T: maximum number of sensing steps after the start
  BeliefConfig belief;
  /// travel.known: what geodesic travel is planned on. Truth: the instance's distance table. Belief: the
  /// robot's belief (Episode::travel_cost), driven and replanned by Episode::apply; needs an instance
  /// with geodesic distances (they say which nodes can be reached at all). A config file's default is
  /// Belief with geodesic travel on imported 2D maps and generated buildings (read_experiment).
  TravelKnown travel_known = TravelKnown::Truth;
  /// travel.inflation (metres, geodesic travel on 2D maps): the robot's footprint radius. Nodes are drawn
  /// only where the robot fits (no obstacle within this radius, centre to centre) and the truth's
  /// distance table keeps that clearance (inflate_obstacles); a belief route keeps it from every cell the
  /// belief holds occupied or the robot bumped into, and a drive stops at a wall the footprint touches.
  /// 0: a point robot, the setting of every published table.
  double travel_inflation = 0.0;
};

/// Throws InputError naming the field (budget, horizon, belief.*, travel.inflation) that is out of range.
void validate(const EpisodeConfig& config);

}  // namespace explore
