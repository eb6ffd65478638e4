#include "explore/core/splits.h"

#include <stdexcept>

#include "explore/error.h"
#include "explore/core/rng.h"

namespace explore {

const char* stream_name(Stream s) {
  switch (s) {
    case Stream::Train:
      return "train";
    case Stream::Validation:
      return "validation";
    case Stream::Dev:
      return "dev";
    case Stream::Test:
      return "test";
    case Stream::Prior:
      return "prior";
  }
  throw std::logic_error("stream_name: unknown stream");
}

Stream parse_eval_split(const std::string& name, const std::string& field) {
  if (name == "dev") return Stream::Dev;
  if (name == "test") return Stream::Test;
  throw InputError(field + ": must be dev or test (train worlds are for explore train only), not '" + name + "'");
}

StreamTags stream_tags(Stream s) {
  switch (s) {
    case Stream::Train:
      return {"train_world", "train_nodeset", "train_episode"};
    case Stream::Validation:
      return {"holdout_world", "holdout_nodeset", "holdout_episode"};
    case Stream::Dev:
      return {"validation_world", "validation_nodeset", "validation_episode"};
    case Stream::Test:
      return {"world", "nodeset", "episode"};
    case Stream::Prior:
      return {"prior_world", "prior_nodeset", "prior_episode"};
  }
  throw std::logic_error("stream_tags: unknown stream");
}

std::uint64_t stream_world_seed(std::uint64_t master, Stream s, std::size_t w) {
  return derive_seed(master, stream_tags(s).world, {w});
}

std::uint64_t stream_node_set_seed(std::uint64_t master, Stream s, std::size_t w, std::size_t k) {
  return derive_seed(master, stream_tags(s).node_set, {w, k});
}

std::uint64_t stream_episode_seed(std::uint64_t master, Stream s, std::size_t i) {
  return derive_seed(master, stream_tags(s).episode, {i});
}

}  // namespace explore
