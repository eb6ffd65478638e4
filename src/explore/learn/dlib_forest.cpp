// dlib's random_forest_regression_trainer: Breiman's random forest with per-tree seeds, so training is
// deterministic whatever the size of dlib's thread pool.
#include <dlib/random_forest.h>

#include <cstring>
#include <sstream>
#include <stdexcept>

#include "explore/error.h"
#include "explore/learn/regressor.h"

namespace explore {
namespace {

using Forest = dlib::random_forest_regression_function<dlib::dense_feature_extractor>;
using Sample = dlib::dense_feature_extractor::sample_type;

Sample to_sample(const FeatureVector& f, int width) {
  Sample s(width);
  for (int i = 0; i < width; ++i) s(i) = f[i];
  return s;
}

/// The widths a forest may have (features.h).
bool known_width(std::size_t w) {
  return w == static_cast<std::size_t>(kFeatureCountBeforeRoutes) || w == static_cast<std::size_t>(kFeatureCount);
}

// dlib's serialize for forests is a hidden friend, found by argument-dependent lookup only, and a
// member named serialize would hide it; hence this free function.
void write_forest(const Forest& forest, std::ostream& out) { serialize(forest, out); }

class DlibForest : public Regressor {
 public:
  explicit DlibForest(Forest forest)
      : forest_(std::move(forest)), width_(static_cast<int>(forest_.get_feature_extractor().max_num_feats())) {}
  void predict(const FeatureVector* rows, std::size_t n, double* out) const override {
    Sample s(width_);
    for (std::size_t r = 0; r < n; ++r) {
      for (int i = 0; i < width_; ++i) s(i) = rows[r][i];
      out[r] = forest_(s);
    }
  }
  int width() const override { return width_; }
  std::string serialize() const override {
    std::ostringstream out;
    write_forest(forest_, out);
    return out.str();
  }

 private:
  Forest forest_;
  int width_;
};

/// Walks bytes in dlib's serialisation format of a random_forest_regression_function (version strings,
/// compressed integers, float_details) without building anything, so that no count in the bytes makes
/// dlib's deserialize() allocate more than the bytes can hold (it resizes a std::vector to any count it
/// reads: 2^40 elements from a count of eight bytes). Throws InputError(origin + ...).
class DlibScan {
 public:
  DlibScan(const std::string& bytes, const std::string& origin) : b_(bytes), origin_(origin) {}

  void forest() {
    version("random_forest_regression_function");
    version("dense_feature_extractor");
    unsigned_int(8);                       // num_feats
    const std::uint64_t trees = count(1);  // std::vector<std::vector<internal_tree_node>>
    for (std::uint64_t t = 0; t < trees; ++t) {
      const std::uint64_t nodes = count(8);  // a node: u32 left, u32 right, float, u32 feature
      for (std::uint64_t n = 0; n < nodes; ++n) {
        unsigned_int(4), unsigned_int(4), floating(), unsigned_int(4);
      }
    }
    const std::uint64_t leaf_sets = count(1);  // std::vector<std::vector<float>>
    for (std::uint64_t t = 0; t < leaf_sets; ++t) {
      const std::uint64_t leaves = count(3);
      for (std::uint64_t n = 0; n < leaves; ++n) floating();
    }
  }

 private:
  [[noreturn]] void fail(const std::string& why) const {
    throw InputError(origin_ + ": malformed random-forest payload (" + why + ")");
  }
  unsigned char byte() {
    if (at_ >= b_.size()) fail("truncated");
    return static_cast<unsigned char>(b_[at_++]);
  }
  /// dlib's unpack_int for an unsigned type of `width` bytes.
  std::uint64_t unsigned_int(unsigned width) {
    const unsigned size = byte() & 0x8F;
    if (size == 0 || size > width) fail("bad integer");
    std::uint64_t v = 0;
    for (unsigned i = 0; i < size; ++i) v |= static_cast<std::uint64_t>(byte()) << (8 * i);
    return v;
  }
  /// dlib's unpack_int for a signed type of `width` bytes.
  void signed_int(unsigned width) {
    const unsigned size = byte() & 0x0F;
    if (size == 0 || size > width) fail("bad integer");
    for (unsigned i = 0; i < size; ++i) byte();
  }
  /// A float in the binary float_details form (int64 mantissa, int16 exponent); dlib's older ASCII
  /// form, which this program never writes, is refused.
  void floating() {
    if (at_ >= b_.size()) fail("truncated");
    if ((static_cast<unsigned char>(b_[at_]) & 0x70) != 0) fail("unsupported float encoding");
    signed_int(8);
    signed_int(2);
  }
  /// A container size, at most what the remaining bytes can hold at `min_bytes` per element.
  std::uint64_t count(std::uint64_t min_bytes) {
    const std::uint64_t n = unsigned_int(8);
    if (n > (b_.size() - at_) / min_bytes) fail("a count of " + std::to_string(n) + " exceeds the payload");
    return n;
  }
  void version(const char* expected) {
    const std::uint64_t n = unsigned_int(8);
    if (n > b_.size() - at_ || b_.compare(at_, n, expected) != 0 || n != std::strlen(expected))
      fail(std::string("expected '") + expected + "'");
    at_ += n;
  }

  const std::string& b_;
  const std::string& origin_;
  std::size_t at_ = 0;
};

/// A loaded forest must be one dlib's predictor can walk: as many leaf sets as trees, features within
/// the feature vector, and every child index naming a later node of the tree or one of its leaves (so
/// each walk ends at a leaf).
void check_forest(const Forest& forest, const std::string& origin) {
  auto fail = [&](const std::string& why) {
    throw InputError(origin + ": malformed random-forest payload (" + why + ")");
  };
  const std::size_t width = forest.get_feature_extractor().max_num_feats();
  if (!known_width(width))
    fail("the forest expects " + std::to_string(width) + " features, not " + std::to_string(kFeatureCountBeforeRoutes) +
         " or " + std::to_string(kFeatureCount));
  const auto& trees = forest.get_internal_tree_nodes();
  const auto& leaves = forest.get_tree_leaves();
  if (trees.size() != leaves.size()) fail("trees and leaf sets differ in number");
  for (std::size_t t = 0; t < trees.size(); ++t) {
    const std::size_t nodes = trees[t].size(), total = nodes + leaves[t].size();
    if (leaves[t].empty()) fail("tree " + std::to_string(t) + " has no leaves");
    for (std::size_t n = 0; n < nodes; ++n) {
      const auto& node = trees[t][n];
      if (node.split_feature >= width)
        fail("tree " + std::to_string(t) + " splits on feature " + std::to_string(node.split_feature));
      for (const std::uint32_t child : {node.left, node.right})
        if (child <= n || child >= total)
          fail("tree " + std::to_string(t) + " node " + std::to_string(n) + " has child " + std::to_string(child));
    }
  }
}

}  // namespace

std::unique_ptr<Regressor> train_dlib_forest(const std::vector<FeatureVector>& x, const std::vector<float>& y,
                                             const ForestConfig& config, std::uint64_t seed, int width) {
  if (!known_width(static_cast<std::size_t>(width))) throw std::logic_error("train_dlib_forest: width");
  dlib::random_forest_regression_trainer<dlib::dense_feature_extractor> trainer;
  trainer.set_num_trees(static_cast<std::size_t>(config.trees));
  trainer.set_min_samples_per_leaf(static_cast<std::size_t>(config.min_samples_per_leaf));
  trainer.set_feature_subsampling_fraction(config.feature_fraction);
  trainer.set_seed(std::to_string(seed));
  std::vector<Sample> xs;
  xs.reserve(x.size());
  for (const auto& f : x) xs.push_back(to_sample(f, width));
  const std::vector<double> ys(y.begin(), y.end());
  return std::make_unique<DlibForest>(trainer.train(xs, ys));
}

std::unique_ptr<Regressor> load_dlib_forest(const std::string& bytes, const std::string& origin) {
  DlibScan(bytes, origin).forest();
  std::istringstream in(bytes);
  Forest forest;
  try {
    deserialize(forest, in);
  } catch (const dlib::serialization_error& e) {
    throw InputError(origin + ": malformed random-forest payload (" + std::string(e.what()).substr(0, 80) + ")");
  }
  if (forest.get_num_trees() == 0) throw InputError(origin + ": model has no trees");
  check_forest(forest, origin);
  return std::make_unique<DlibForest>(std::move(forest));
}

}  // namespace explore
