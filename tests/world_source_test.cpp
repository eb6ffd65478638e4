// The world-source registry (experiment/world_source.h): every file source is listed with its traits,
// the sources are exclusive, and a source's own parameters reach its loader.
#include <gtest/gtest.h>

#include "explore/experiment/config_tree.h"
#include "explore/experiment/experiment.h"
#include "explore/experiment/instances.h"
#include "explore/experiment/standard_policies.h"
#include "test_util.h"

namespace explore {
namespace {

ExperimentConfig read(const std::string& yaml, const std::string& origin = "sources.yaml") {
  ConfigTree t = ConfigTree::from_string(yaml, origin);
  ExperimentConfig c = read_experiment(t, explore::standard_policies());
  t.check_unknown_keys();
  return c;
}

TEST(WorldSources, TheRegistryListsEveryFileSourceWithItsTraits) {
  std::vector<std::string> names;
  for (const WorldSourceKind& k : world_source_kinds()) {
    names.push_back(k.name);
    EXPECT_FALSE(k.summary.empty()) << k.name;
    EXPECT_TRUE(k.read && k.load) << k.name;
  }
  EXPECT_EQ(names, (std::vector<std::string>{"maps", "scenes", "tum"}));
  const ExperimentConfig maps = read("world: {maps: [a.pgm], resolution: 0.05}\n");
  EXPECT_EQ(maps.world.name(), "maps");
  EXPECT_FALSE(maps.world.volumetric());
  EXPECT_TRUE(maps.world.imported());
  const ExperimentConfig tum = read("world: {tum: [seq]}\n");
  EXPECT_TRUE(tum.world.volumetric());
  EXPECT_TRUE(tum.world.nodes_are_frames());
  EXPECT_EQ(tum.sensor.kind, SensorKind::DepthCamera);
  const ExperimentConfig gen = read("world: {generator: ladder}\n");
  EXPECT_FALSE(gen.world.from_files());
  EXPECT_EQ(gen.world.name(), "ladder");
  EXPECT_EQ(gen.world.kind_name(), "generator");
}

TEST(WorldSources, AreExclusiveAndKeepTheirParametersToThemselves) {
  explore_test::expect_input_error([] { read("world: {maps: [a.pgm], scenes: [b.ply]}\n"); },
                                   "world.generator, world.maps, world.scenes, world.tum are exclusive");
  explore_test::expect_input_error([] { read("world: {generator: block_world, tum: [seq]}\n"); }, "are exclusive");
  // Another source's parameters are unknown keys, not silently ignored ones.
  explore_test::expect_input_error([] { read("world: {maps: [a.pgm], resolution: 0.05, frame_step: 2}\n"); },
                                   "world.frame_step");
  explore_test::expect_input_error([] { read("world: {scenes: [a.ply], scale: furlong}\n"); }, "world.scale");
  explore_test::expect_input_error([] { read("world: {tum: [seq]}\nsensor: {camera: {fx: 500}}\n"); },
                                   "'sensor.camera.fx' does not apply to world.tum");
  explore_test::expect_input_error(
      [] {
        read("world: {tum: [seq], camera: {width: 64, height: 48, cx: 32, cy: 24}}\nsensor: {camera: {stride: 100}}\n");
      },
      "at most the recording's image size");
}

TEST(WorldSources, ASourcesParametersReachItsLoader) {
  explore_test::TempDir dir("world_sources");
  std::vector<std::vector<int>> rows(20, std::vector<int>(30, 254));
  for (int x = 0; x < 30; ++x) rows[10][x] = 0;
  explore_test::write_pgm_p5(dir.file("wall.pgm"), rows);
  // The file is named relative to the config's folder.
  const ExperimentConfig c = read("world: {maps: [wall.pgm], resolution: 0.25}\nnodes: 5\n", dir.file("maps.yaml"));
  EXPECT_EQ(c.world.files, std::vector<std::string>{dir.file("wall.pgm")});
  const World w = build_world(c, 0);
  EXPECT_EQ(w.geometry.resolution, 0.25);
  EXPECT_EQ(w.geometry.width, 30);
  EXPECT_EQ(w.geometry.height, 20);
}

}  // namespace
}  // namespace explore
