// Reading the train.* section: the trainer's own parameters (learn/trainer.h), read with the same rules
// as every other section.
#include "explore/error.h"
#include "explore/experiment/config_params.h"
#include "explore/experiment/experiment.h"

namespace explore {

TrainConfig read_train_config(ConfigTree& t) {
  TrainConfig c;
  c.iterations = t.get_int("train.iterations", c.iterations);
  c.points_per_iteration = t.get_int("train.points_per_iteration", c.points_per_iteration);
  c.alpha = t.get_double("train.alpha", c.alpha);
  c.worlds = t.get_int("train.worlds", c.worlds);
  c.node_sets = t.get_int("train.node_sets", c.node_sets);
  c.validation_worlds = t.get_int("train.validation_worlds", c.validation_worlds);
  c.validation_node_sets = t.get_int("train.validation_node_sets", c.validation_node_sets);
  c.query_all_actions = t.get_bool("train.query_all_actions", c.query_all_actions);
  c.online = t.get_bool("train.online", c.online);
  c.max_train_points = t.get_int("train.max_train_points", c.max_train_points);
  if (c.max_train_points < 0) throw InputError(t.where("train.max_train_points") + " must be >= 0 (0 = no cap)");
  c.subsample = t.get_string("train.subsample", c.subsample);
  if (c.subsample != "rows" && c.subsample != "states")
    throw InputError(t.where("train.subsample") + " must be 'rows' or 'states'");
  c.selection_window = t.get_int("train.selection_window", c.selection_window);
  c.actions_per_state = t.get_int("train.actions_per_state", c.actions_per_state);
  c.label = t.get_string("train.label", c.label);
  if (c.actions_per_state < 1) throw InputError(t.where("train.actions_per_state") + " must be at least 1");
  if (c.label != "q" && c.label != "advantage")
    throw InputError(t.where("train.label") + " must be 'q' or 'advantage'");
  if (c.label == "advantage" && c.actions_per_state < 2 && !c.query_all_actions)
    throw InputError(t.where("train.label") +
                     " 'advantage' needs train.actions_per_state >= 2 or train.query_all_actions");
  auto& r = c.regressor;
  r.kind = t.get_string("train.regressor", r.kind);
  // Every registered group's parameters, under train.<group>.<key> (learn/regressor.h).
  for (const auto& [group, params] : r.groups()) {
    ConfigParamReader reader(t, "train." + group + ".");
    params->visit(reader);
  }
  if (t.has("train.features")) {
    c.features = FeatureMask::from_names(t.get_strings("train.features", {}), t.where("train.features"));
    if (c.features.names().empty()) throw InputError(t.where("train.features") + " must name at least one feature");
  } else {
    t.get_strings("train.features", c.features.names());  // records the default in the resolved config
  }
  c.oracle.replan = t.get_bool("train.oracle_replan", c.oracle.replan);
  read_oracle_planner(t, c.oracle);  // the evaluated oracle's keys, then the labels' own
  read_oracle_planner(t, c.oracle, "train.oracle");
  c.rollout = t.get_string("train.rollout", c.rollout);
  if (c.rollout != "oracle" && c.rollout != "learner" && c.rollout != "mixture")
    throw InputError(t.where("train.rollout") + " must be 'oracle', 'learner' or 'mixture'");
  auto positive = [&](int v, const char* key) {
    if (v < 1) throw InputError(t.where(key) + " must be at least 1");
  };
  positive(c.iterations, "train.iterations");
  positive(c.selection_window, "train.selection_window");
  positive(c.points_per_iteration, "train.points_per_iteration");
  positive(c.worlds, "train.worlds");
  positive(c.node_sets, "train.node_sets");
  positive(c.validation_worlds, "train.validation_worlds");
  positive(c.validation_node_sets, "train.validation_node_sets");
  if (c.iterations > 100000) throw InputError(t.where("train.iterations") + " must be at most 100000");
  // Training holds every instance and every iteration's units: bound them before anything is built
  // (2e9 worlds overflowed the instance count; the same million as eval.worlds x eval.node_sets).
  if (static_cast<long long>(c.worlds) * c.node_sets > 1000000)
    throw InputError(t.where("train.node_sets") + " times train.worlds must be at most 1000000 instances");
  if (static_cast<long long>(c.validation_worlds) * c.validation_node_sets > 1000000)
    throw InputError(t.where("train.validation_node_sets") +
                     " times train.validation_worlds must be at most 1000000 instances");
  if (c.points_per_iteration > 10000000)
    throw InputError(t.where("train.points_per_iteration") + " must be at most 10000000");
  if (!(c.alpha >= 0 && c.alpha <= 1)) throw InputError(t.where("train.alpha") + " must be in [0, 1]");
  if (r.params<BoostConfig>().objective == "pairwise" && c.actions_per_state < 2 && !c.query_all_actions)
    throw InputError(
        t.where("train.boost.objective") +
        " 'pairwise' compares actions of one state: it needs train.actions_per_state >= 2 or train.query_all_actions");
  try {
    validate(c.regressor, "train.");
  } catch (const InputError& e) {
    throw InputError(t.origin() + ": " + e.what());
  }
  return c;
}

}  // namespace explore
