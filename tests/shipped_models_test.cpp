// The pretrained models of models/ (models/README.md, studies/ship-models.yaml): every one loads with
// this build, beats random on a small instance of its own preset (dev split), and reproduces exactly
// its recorded score on a few of the test instances of its README score (models/subset_scores.json).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "explore/evaluation.h"
#include "explore/learn/q_model.h"

namespace explore {
namespace {

struct ShippedModel {
  const char* name;                ///< models/NAME.bin
  const char* config;              ///< the preset it was trained with (the instances it is tested on here)
  std::vector<std::string> small;  ///< overrides that make the instances small
};

void PrintTo(const ShippedModel& m, std::ostream* os) { *os << m.name; }

const std::vector<ShippedModel>& shipped_models() {
  static const std::vector<ShippedModel> models = {
      {"paper2d_parallel_lines", "configs/paper2d_parallel_lines.yaml", {"eval.worlds=2", "eval.node_sets=2"}},
      {"paper2d_periphery_blocks", "configs/paper2d_periphery_blocks.yaml", {"eval.worlds=2", "eval.node_sets=2"}},
      {"paper2d_poisson_disks", "configs/paper2d_poisson_disks.yaml", {"eval.worlds=2", "eval.node_sets=2"}},
      {"paper2d_block_world", "configs/paper2d_block_world.yaml", {"eval.worlds=2", "eval.node_sets=2"}},
      // Fewer nodes and steps: the geodesic tables of 300 nodes on 0.05 m floor plans, and the desk's
      // camera views, made these the slowest tests under ASan (86 s and 27 s of the suite).
      {"real2d", "configs/real2d_train.yaml", {"eval.worlds=2", "eval.node_sets=2", "nodes=100", "horizon=15"}},
      {"real2d_learner_rollouts",
       "configs/real2d_train.yaml",
       {"eval.worlds=2", "eval.node_sets=2", "nodes=100", "horizon=15"}},
      {"paper3d_office_desk", "configs/paper3d_office_desk.yaml", {"eval.worlds=2", "eval.node_sets=1", "nodes=30"}},
  };
  return models;
}

class ShippedModels : public ::testing::TestWithParam<ShippedModel> {};

TEST_P(ShippedModels, LoadsAndBeatsRandomOnASmallInstance) {
  const ShippedModel& m = GetParam();
  const std::string source = EXPLORE_SOURCE_DIR;
  const std::string model = source + "/models/" + m.name + ".bin";
  ASSERT_TRUE(std::filesystem::exists(model))
      << model << " is not shipped (scripts/study.py studies/ship-models.yaml makes it)";
  EXPECT_NO_THROW(QModel::load(model));
  EvaluationOptions options;
  options.config_path = source + "/" + m.config;
  options.overrides = m.small;
  options.overrides.push_back("policies=[random,explore:" + model + "]");
  options.threads = 2;
  options.html = false;
  const EvaluationOutcome outcome = run_evaluation(options);
  ASSERT_EQ(outcome.policies.size(), 2u);
  EXPECT_GT(outcome.policies[1].mean, outcome.policies[0].mean)
      << m.name << ": ExpLOre " << outcome.policies[1].mean << ", random " << outcome.policies[0].mean;
}

// Each model on a few of the test instances of its models/README.md score: the scores that
// studies/ship-models.yaml recorded in models/subset_scores.json, reproduced exactly by this build (the
// same instances, no output directory, so no test look is logged).
TEST_P(ShippedModels, ReproducesItsTestSubsetScore) {
  const ShippedModel& m = GetParam();
  const std::string source = EXPLORE_SOURCE_DIR;
  std::ifstream in(source + "/models/subset_scores.json");
  ASSERT_TRUE(in) << "models/subset_scores.json is missing (scripts/study.py studies/ship-models.yaml writes it)";
  const nlohmann::json scores = nlohmann::json::parse(in);
  ASSERT_TRUE(scores["models"].contains(m.name)) << m.name << " has no recorded subset score";
  const auto& want = scores["models"][m.name];
  EvaluationOptions options;
  options.config_path = source + "/" + want["config"].get<std::string>();
  for (const auto& o : want["overrides"]) {
    std::string set = o.get<std::string>();
    const std::size_t shared = set.find("../shared/");  // relative to the repository root, as in the presets
    if (shared != std::string::npos) {
      if (!std::filesystem::exists(source + "/../shared/data/maps2d"))
        GTEST_SKIP() << "../shared/data/maps2d is absent: " << m.name << "'s test instances are on the shared maps";
      set.replace(shared, 3, source + "/../");
    }
    options.overrides.push_back(set);
  }
  options.overrides.push_back("policies=[explore:" + source + "/models/" + m.name + ".bin]");
  options.split = want["split"].get<std::string>();
  options.threads = 2;
  options.html = false;
  const EvaluationOutcome outcome = run_evaluation(options);
  ASSERT_EQ(outcome.policies.size(), 1u);
  const auto expected = want["final_per_instance"].get<std::vector<double>>();
  EXPECT_EQ(outcome.policies[0].final_per_instance, expected) << m.name << " on its test subset";
}

INSTANTIATE_TEST_SUITE_P(Models, ShippedModels, ::testing::ValuesIn(shipped_models()),
                         [](const ::testing::TestParamInfo<ShippedModel>& info) {
                           return std::string(info.param.name);
                         });

}  // namespace
}  // namespace explore
