// Regressor parameter groups (learn/regressor.h): RegressorConfig holds one group per group name of the
// registry's kinds, copies deeply, and the train section reads every group's keys under
// train.<group>.* and records them in the resolved config, so that a kind with parameters of its own
// needs its file and its registry line only.
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "explore/experiment/config_tree.h"
#include "explore/experiment/experiment.h"
#include "explore/learn/regressor.h"

namespace explore {
namespace {

/// The keys of a group, in visit order.
std::vector<std::string> keys_of(RegressorParams& params) {
  struct Lister : ParamVisitor {
    std::vector<std::string> keys;
    void operator()(const char* key, int&) override { keys.emplace_back(key); }
    void operator()(const char* key, double&) override { keys.emplace_back(key); }
    void operator()(const char* key, std::string&) override { keys.emplace_back(key); }
  } lister;
  params.visit(lister);
  return lister.keys;
}

TEST(RegressorParams, TheConfigHoldsEachGroupOfTheRegistryOnceAndCopiesDeeply) {
  RegressorConfig config;
  std::set<std::string> wanted;
  for (const RegressorKind& k : regressor_kinds()) {
    wanted.insert(k.params_group);
    EXPECT_NO_THROW(config.group(k.params_group)) << k.name;
  }
  EXPECT_EQ(config.groups().size(), wanted.size());
  EXPECT_THROW(config.group("no_such_group"), std::logic_error);
  RegressorConfig copy = config;
  copy.params<ForestConfig>().trees = 7;
  copy.params<BoostConfig>().objective = "pairwise";
  EXPECT_EQ(config.params<ForestConfig>().trees, ForestConfig().trees);
  EXPECT_EQ(config.params<BoostConfig>().objective, BoostConfig().objective);
  config = copy;
  copy.params<ForestConfig>().trees = 9;
  EXPECT_EQ(config.params<ForestConfig>().trees, 7);
}

TEST(RegressorParams, EveryGroupsKeysAreReadUnderTrainAndRecorded) {
  ConfigTree tree = ConfigTree::from_string(
      "train:\n  forest:\n    trees: 12\n    feature_fraction: 0.5\n  boost:\n    objective: pairwise\n"
      "    rounds: 30\n  actions_per_state: 4\n",
      "test");
  const TrainConfig c = read_train_config(tree);
  tree.check_unknown_keys();
  EXPECT_EQ(c.regressor.params<ForestConfig>().trees, 12);
  EXPECT_DOUBLE_EQ(c.regressor.params<ForestConfig>().feature_fraction, 0.5);
  EXPECT_EQ(c.regressor.params<BoostConfig>().objective, "pairwise");
  EXPECT_EQ(c.regressor.params<BoostConfig>().rounds, 30);
  // Every key of every group is in the resolved config, given or not.
  const auto resolved = tree.resolved();
  RegressorConfig defaults;
  for (const auto& [group, params] : defaults.groups())
    for (const std::string& key : keys_of(*params))
      EXPECT_TRUE(resolved["train"][group].contains(key)) << "train." << group << "." << key;
}

TEST(RegressorParams, AGroupsCheckNamesItsKey) {
  RegressorConfig config;
  config.params<ForestConfig>().min_samples_per_leaf = 0;
  try {
    validate(config, "train.");
    ADD_FAILURE() << "min_samples_per_leaf 0 was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "train.forest.min_samples_per_leaf: must be at least 1");
  }
  config = RegressorConfig();
  config.kind = "xgboost_forest";
  config.params<BoostConfig>().objective = "pairwise";
  try {
    validate(config, "train.");
    ADD_FAILURE() << "pairwise with xgboost_forest was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "train.boost.objective: 'pairwise' needs train.regressor: xgboost_boosted, not 'xgboost_forest'");
  }
}

}  // namespace
}  // namespace explore
