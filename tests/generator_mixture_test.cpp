// Mixtures of generators and resolutions as one world distribution (world/generator.h,
// experiment/generator_config.h).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "explore/error.h"
#include "explore/experiment/config_tree.h"
#include "explore/experiment/generator_config.h"
#include "explore/world/generator.h"

namespace explore {
namespace {

GeneratorMixture plans_and_blocks() {
  GeneratorConfig plan("floor_plan"), blocks("block_world");
  blocks.width = blocks.height = 900, blocks.resolution = 0.05;
  GeneratorMixture m;
  m.generators = {plan, blocks};
  m.weights = {3, 1};
  m.resolutions = {0.05, 0.1};
  return m;
}

TEST(GeneratorMixture, EachWorldDrawsItsGeneratorAndResolutionFromItsSeed) {
  const GeneratorMixture m = plans_and_blocks();
  EXPECT_NO_THROW(validate(m, "world."));
  EXPECT_EQ(m.name(), "floor_plan+block_world");
  int plans = 0, fine = 0;
  const int n = 400;
  for (int seed = 0; seed < n; ++seed) {
    const GeneratorConfig a = m.draw(seed), b = m.draw(seed);
    EXPECT_EQ(a.name(), b.name());
    EXPECT_EQ(a.resolution, b.resolution);
    plans += a.name() == "floor_plan";
    fine += a.resolution == 0.05;
    EXPECT_NEAR(a.width * a.resolution, 45.0, 1e-9) << "the metric extent is kept";
    EXPECT_EQ(a.width, a.resolution == 0.05 ? 900 : 450);
  }
  // Weights 3 : 1 and two resolutions: binomial standard deviations of about 0.022 and 0.025.
  EXPECT_NEAR(plans / double(n), 0.75, 0.08);
  EXPECT_NEAR(fine / double(n), 0.5, 0.09);
  const World w = generate_world(m, 11);
  const GeneratorConfig drawn = m.draw(11);
  EXPECT_EQ(w.cells, generate_world(drawn, 11).cells);
  EXPECT_EQ(w.geometry.width, drawn.width);
}

TEST(GeneratorMixture, OneGeneratorIsExactlyThatGenerator) {
  GeneratorMixture m;
  m.generators = {GeneratorConfig("periphery_blocks")};
  for (std::uint64_t seed : {1u, 2u, 3u})
    EXPECT_EQ(generate_world(m, seed).cells, generate_world(GeneratorConfig("periphery_blocks"), seed).cells);
}

TEST(GeneratorMixture, BadMixturesAreRefusedByField) {
  auto message = [](const GeneratorMixture& m) {
    try {
      validate(m, "world.");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  GeneratorMixture m = plans_and_blocks();
  m.weights = {1};
  EXPECT_EQ(message(m), "world.generator_weights: needs one weight per generator (2)");
  m = plans_and_blocks();
  m.weights = {1, 0};
  EXPECT_EQ(message(m), "world.generator_weights: must be positive");
  m = plans_and_blocks();
  m.resolutions = {0.05, -1};
  EXPECT_EQ(message(m), "world.resolutions: must be positive metres per cell");
  m = plans_and_blocks();
  m.generators.push_back(GeneratorConfig("ladder"));
  m.weights.push_back(1);
  EXPECT_EQ(message(m), "world.generators: mixes 2D and 3D generators (floor_plan and ladder)");
  m = plans_and_blocks();
  m.resolutions = {0.001};  // 45 m in 1 mm cells: above the cell limit
  EXPECT_NE(message(m).find("world.resolutions: 0.001"), std::string::npos) << message(m);
}

TEST(GeneratorMixture, IsReadFromTheConfiguration) {
  ConfigTree t = ConfigTree::from_string(
      "world:\n"
      "  generators: [floor_plan, block_world]\n"
      "  generator_weights: [1, 2]\n"
      "  resolutions: [0.05, 0.1]\n"
      "  width: 600\n"
      "  height: 500\n"
      "  block_world: {count_min: 3}\n"
      "  floor_plan: {furniture_max: 2}\n",
      "mix.yaml");
  GeneratorMixture m;
  read_generators(t, m);
  EXPECT_NO_THROW(t.check_unknown_keys());
  ASSERT_EQ(m.generators.size(), 2u);
  EXPECT_EQ(m.generators[1].get("count_min"), 3);
  EXPECT_EQ(m.generators[0].get("furniture_max"), 2);
  for (const auto& g : m.generators) {
    EXPECT_EQ(g.width, 600);
    EXPECT_EQ(g.height, 500);
    EXPECT_DOUBLE_EQ(g.resolution, 0.05) << "the first generator's default grid";
  }
  EXPECT_EQ(m.weights, (std::vector<double>{1, 2}));
  EXPECT_EQ(m.resolutions, (std::vector<double>{0.05, 0.1}));

  ConfigTree both = ConfigTree::from_string("world: {generator: floor_plan, generators: [block_world]}\n", "both.yaml");
  try {
    read_generators(both, m);
    FAIL() << "world.generator and world.generators together accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("exclusive"), std::string::npos) << e.what();
  }
  ConfigTree twice = ConfigTree::from_string("world: {generators: [block_world, block_world]}\n", "twice.yaml");
  EXPECT_THROW(read_generators(twice, m), InputError);
}

}  // namespace
}  // namespace explore
