#pragma once
// The seed streams of an experiment. Every world, node set and episode is drawn from the master seed
// and the name of its stream, so that no two streams can share a world or a node set:
//   train       training worlds and node sets (explore train)
//   validation  the trainer's own validation worlds (its choice of iteration), used by nothing else
//   dev         `explore eval` by default: every choice (λ, learner variant, features,
//               hyper-parameters) is made here, on worlds the trainer never saw
//   test        `explore eval --split test` only: final numbers, made once
//   prior       the hallucinating oracle's pool of prior worlds
// The dev and test tags are those the streams had before they were named (dev = "validation_*", the
// trainer's validation stream until it got its own "holdout_*"; test = the evaluation's untagged
// "world" / "nodeset"), so earlier evaluations keep their worlds.
#include <cstddef>
#include <cstdint>
#include <string>

namespace explore {

enum class Stream { Train, Validation, Dev, Test, Prior };

/// Every stream, in the order above.
constexpr Stream kStreams[] = {Stream::Train, Stream::Validation, Stream::Dev, Stream::Test, Stream::Prior};

/// "train", "validation", "dev", "test", "prior".
const char* stream_name(Stream stream);
/// Parses "dev" or "test" (the evaluation splits); throws InputError naming `field` otherwise.
Stream parse_eval_split(const std::string& name, const std::string& field);

/// The seed world w of a stream is generated from.
std::uint64_t stream_world_seed(std::uint64_t master, Stream stream, std::size_t w);
/// The seed node set k of world w of a stream is drawn from (the prior has no node sets of its own).
std::uint64_t stream_node_set_seed(std::uint64_t master, Stream stream, std::size_t w, std::size_t k);
/// The parent seed of the episodes on instance i of a stream (one child per policy name).
std::uint64_t stream_episode_seed(std::uint64_t master, Stream stream, std::size_t i);

/// The derive_seed tags behind a stream's worlds, node sets and episodes (results.json records them).
struct StreamTags {
  const char* world;
  const char* node_set;
  const char* episode;
};
StreamTags stream_tags(Stream stream);

}  // namespace explore
