// Planner::from_config_file (include/explore/planner.h): the online planner configured from the CLI's
// YAML. In the full library, since reading a configuration builds its world (map import, generators)
// and names every policy, the learned ones included; the Planner itself is in explore::core
// (online/planner.cpp).
#include "explore/planner.h"

#include "explore/environment.h"
#include "explore/error.h"
#include "explore/experiment/config_tree.h"
#include "explore/experiment/experiment.h"
#include "explore/experiment/instances.h"
#include "explore/api/api_policies.h"
#include "explore/model.h"

namespace explore {

Planner Planner::from_config_file(const std::string& path, const std::vector<std::string>& overrides) {
  ConfigTree tree = ConfigTree::from_file(path);
  for (const std::string& o : overrides) tree.apply_override(o);
  const bool travel_given = tree.has("travel.cost");
  ExperimentConfig experiment = read_experiment(tree, api_policies());
  // An imported map's default is geodesic travel, on a floor plan this planner does not have: online,
  // travel is measured in straight lines, or planned on the planner's own belief (travel.known: belief).
  const bool on_belief = experiment.episode.travel_known == TravelKnown::Belief;
  if (!travel_given && !on_belief) experiment.travel = TravelCost::Euclidean;
  PlannerConfig c;
  c.policy = experiment.planner_policy.empty() ? experiment.policies.front() : experiment.planner_policy;
  read_train_config(tree);  // a config may carry the train section it was trained with
  tree.check_unknown_keys();
  if (experiment.travel == TravelCost::Geodesic && !on_belief)
    throw InputError(path +
                     ": travel.cost: geodesic travel on the truth needs the ground truth's floor plan, which an "
                     "online planner does not have; plan on its own belief (travel.known: belief) or measure "
                     "straight lines (travel.cost: euclidean)");
  if (experiment.world.nodes_are_frames())
    throw InputError(path + ": world." + experiment.world.name() +
                     ": a recorded sequence has no grid of its own to plan on; give the planner "
                     "a grid (PlannerConfig) or a map");
  const World world = build_world(experiment, 0);
  c.grid = world.geometry;
  c.outside.resize(world.cells.size());
  bool any_outside = false;
  for (std::size_t i = 0; i < world.cells.size(); ++i)
    any_outside |= (c.outside[i] = world.cells[i] == CellState::Outside);
  if (!any_outside) c.outside.clear();
  c.sensor = experiment.sensor;
  c.episode = experiment.episode;
  c.lambda = experiment.policy.lambda;
  c.seed = experiment.seed;
  c.threads = experiment.threads;
  c.policy_plugins = {learned_policies(), callback_policies()};
  try {
    return Planner(std::move(c));
  } catch (const InputError& e) {
    throw InputError(path + ": " + e.what());
  }
}

}  // namespace explore
