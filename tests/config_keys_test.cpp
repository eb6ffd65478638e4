// The keys of the planner and the baselines: oracle.exponents, oracle.local_search and lambdas, read
// with the same rules as every other key (one clear error naming the key).
#include <gtest/gtest.h>

#include <string>

#include "explore/error.h"
#include "explore/experiment/config_tree.h"
#include "explore/experiment/experiment.h"
#include "explore/experiment/standard_policies.h"

namespace explore {
namespace {

ExperimentConfig read(const std::string& extra) {
  ConfigTree t =
      ConfigTree::from_string("world: {generator: block_world, width: 50, height: 50}\n" + extra, "test.yaml");
  ExperimentConfig c = read_experiment(t, explore::standard_policies());
  read_train_config(t);
  t.check_unknown_keys();
  return c;
}

std::string error_of(const std::string& extra) {
  try {
    read(extra);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ConfigKeys, EachHeuristicCanHaveItsOwnLambda) {
  const ExperimentConfig c = read("lambda: 0.2\nlambdas: {average_entropy: 0.5, proximity_count: 0}\n");
  EXPECT_EQ(c.policy.lambda_for("average_entropy"), 0.5);
  EXPECT_EQ(c.policy.lambda_for("proximity_count"), 0.0);
  EXPECT_EQ(c.policy.lambda_for("occlusion_aware"), 0.2) << "a heuristic not named uses lambda";
  EXPECT_TRUE(read("lambdas: {}\n").policy.heuristic_lambda.empty());
  EXPECT_NE(error_of("lambdas: {averge_entropy: 0.5}\n").find("lambdas.averge_entropy"), std::string::npos);
  EXPECT_NE(error_of("lambdas: {average_entropy: -1}\n").find("lambdas.average_entropy"), std::string::npos);
}

TEST(ConfigKeys, TheOraclePlannerIsReadAndChecked) {
  const ExperimentConfig d = read("");
  EXPECT_EQ(d.policy.oracle.exponents, (std::vector<double>{1.0, 0.0}));
  EXPECT_EQ(d.policy.oracle.local_search, LocalSearch::Best);
  EXPECT_FALSE(d.policy.oracle.replan) << "the labels' roll-out follows its first plan by default";
  const ExperimentConfig c = read("oracle: {exponents: [1, 0.5, 0], local_search: each}\n");
  EXPECT_EQ(c.policy.oracle.exponents, (std::vector<double>{1.0, 0.5, 0.0}));
  EXPECT_EQ(c.policy.oracle.local_search, LocalSearch::Each);
  EXPECT_NE(error_of("oracle: {exponents: []}\n").find("oracle.exponents"), std::string::npos);
  EXPECT_NE(error_of("oracle: {exponents: [1, -2]}\n").find("oracle.exponents"), std::string::npos);
  EXPECT_NE(error_of("oracle: {local_search: sometimes}\n").find("oracle.local_search"), std::string::npos);
  EXPECT_NE(error_of("oracle: {horizon: 3}\n").find("oracle.horizon"), std::string::npos);
}

}  // namespace
}  // namespace explore
