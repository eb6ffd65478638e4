// The seed streams (config/splits.h): train, dev, test and the prior never share a world or a node-set
// seed, and the trainer and the evaluation draw from the streams they are meant to.
#include <gtest/gtest.h>

#include <iterator>
#include <set>

#include "explore/error.h"
#include "explore/eval/evaluate.h"
#include "explore/experiment/config_tree.h"
#include "explore/experiment/experiment.h"
#include "explore/experiment/standard_policies.h"

namespace explore {
namespace {

TEST(Splits, NoTwoStreamsShareAWorldOrANodeSetSeed) {
  const auto& streams = kStreams;
  ASSERT_EQ(std::size(streams), 5u);
  for (std::uint64_t master : {1ull, 2ull, 7ull, 12345ull, 0xFFFFFFFFFFFFFFFFull}) {
    std::set<std::uint64_t> worlds, node_sets;
    std::size_t world_count = 0, node_set_count = 0;
    for (Stream s : streams) {
      for (std::size_t w = 0; w < 2000; ++w) {
        worlds.insert(stream_world_seed(master, s, w));
        ++world_count;
        if (s == Stream::Prior || w >= 200) continue;
        for (std::size_t k = 0; k < 100; ++k) {
          node_sets.insert(stream_node_set_seed(master, s, w, k));
          ++node_set_count;
        }
      }
    }
    EXPECT_EQ(worlds.size(), world_count) << "seed " << master << ": two streams (or two worlds) share a world seed";
    EXPECT_EQ(node_sets.size(), node_set_count) << "seed " << master << ": two streams share a node-set seed";
  }
}

TEST(Splits, EvaluationDrawsFromItsSplitAndDefaultsToDev) {
  auto config = [](const std::string& extra) {
    ConfigTree t = ConfigTree::from_string("world: {generator: block_world, width: 50, height: 50}\n" + extra, "test");
    return read_experiment(t, explore::standard_policies());
  };
  const ExperimentConfig dev = config(""), test = config("split: test\n");
  EXPECT_EQ(dev.split, Stream::Dev);
  EXPECT_EQ(test.split, Stream::Test);
  EXPECT_EQ(world_seed(dev, 3), stream_world_seed(dev.seed, Stream::Dev, 3));
  EXPECT_EQ(world_seed(test, 3), stream_world_seed(test.seed, Stream::Test, 3));
  EXPECT_NE(build_world(dev, 0).cells, build_world(test, 0).cells);
  EXPECT_THROW(config("split: train\n"), InputError);
}

}  // namespace
}  // namespace explore
