// The pretrained models of models/ (models/README.md, scripts/train-models.sh): every one loads with
// this build and beats random on a small instance of its own preset (dev split, so the test instances
// of its README score stay unseen).
#include <gtest/gtest.h>

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "explore/evaluation.h"
#include "explore/learn/q_model.h"

namespace explore {
namespace {

struct ShippedModel {
  const char* name;    ///< models/NAME.bin
  const char* config;  ///< the preset it was trained with (the instances it is tested on here)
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
      {"paper3d_office_desk", "configs/paper3d_office_desk.yaml", {"eval.worlds=2", "eval.node_sets=1", "nodes=30"}},
  };
  return models;
}

class ShippedModels : public ::testing::TestWithParam<ShippedModel> {};

TEST_P(ShippedModels, LoadsAndBeatsRandomOnASmallInstance) {
  const ShippedModel& m = GetParam();
  const std::string source = EXPLORE_SOURCE_DIR;
  const std::string model = source + "/models/" + m.name + ".bin";
  ASSERT_TRUE(std::filesystem::exists(model)) << model << " is not shipped (scripts/train-models.sh makes it)";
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

INSTANTIATE_TEST_SUITE_P(Models, ShippedModels, ::testing::ValuesIn(shipped_models()),
                         [](const ::testing::TestParamInfo<ShippedModel>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace explore
