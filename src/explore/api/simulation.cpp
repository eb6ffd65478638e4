#include "explore/simulation.h"

#include "explore/api/api_policies.h"
#include "explore/error.h"
#include "explore/eval/evaluate.h"
#include "explore/experiment/config_tree.h"
#include "explore/experiment/experiment.h"

namespace explore {

World load_world(const std::string& config_path, std::size_t index, const std::vector<std::string>& overrides) {
  ConfigTree tree = ConfigTree::from_file(config_path);
  for (const std::string& o : overrides) tree.apply_override(o);
  const ExperimentConfig config = read_experiment(tree, api_policies());
  read_train_config(tree);  // a config may carry the train section it was trained with
  tree.check_unknown_keys();
  if (index >= static_cast<std::size_t>(config.world_count()))
    throw InputError(config_path + ": world " + std::to_string(index) + " does not exist (" +
                     std::to_string(config.world_count()) + " worlds)");
  return build_world(config, index);
}

}  // namespace explore
