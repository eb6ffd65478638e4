#pragma once
// How travel between sensing poses is measured and on what it is planned (travel.cost, travel.known;
// docs/CONFIG.md "Travel"): the modes alone, for the public headers (the searches are world/geodesic.h).
#include <string>

namespace explore {

/// How the travel cost between two nodes is measured.
enum class TravelCost {
  Euclidean,  ///< straight-line distance, through obstacles (the paper's setting)
  Geodesic,   ///< shortest path through the world's free cells (travel_distance_table)
};

/// What geodesic travel is planned on (travel.known, docs/CONFIG.md "Travel").
enum class TravelKnown {
  Truth,   ///< the ground truth's free cells: the robot is told the floor plan (and the objects)
  Belief,  ///< the robot's own belief, free or unknown, replanned at each step and on each contact
};

/// "truth" or "belief"; throws InputError naming `field` otherwise.
TravelKnown parse_travel_known(const std::string& name, const std::string& field);

/// "euclidean" or "geodesic"; throws InputError naming `field` otherwise.
TravelCost parse_travel_cost(const std::string& name, const std::string& field);
const char* travel_cost_name(TravelCost cost);

}  // namespace explore
