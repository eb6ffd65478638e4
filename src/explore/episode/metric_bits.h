#pragma once
// One bit per registered metric, for each node's cached gains (Episode::gain): a byte while there are at
// most 8 metrics (the memory of today's episodes), a wider word up to 64, a std::bitset beyond, so the
// number of metrics a build registers has no cap.
#include <bitset>
#include <cstdint>
#include <type_traits>

namespace explore {

template <int N>
class MetricBits {
  static_assert(N >= 1, "at least one metric");

 public:
  /// Every bit set: the node's whole gain vector is current.
  bool all() const {
    if constexpr (kWord)
      return bits_ == kAll;
    else
      return bits_.all();
  }
  bool any() const {
    if constexpr (kWord)
      return bits_ != 0;
    else
      return bits_.any();
  }
  bool test(int k) const {
    if constexpr (kWord)
      return (bits_ >> k & 1u) != 0;
    else
      return bits_.test(static_cast<std::size_t>(k));
  }
  void set(int k) {
    if constexpr (kWord)
      bits_ = static_cast<Word>(bits_ | static_cast<Word>(Word{1} << k));
    else
      bits_.set(static_cast<std::size_t>(k));
  }
  void set_all() {
    if constexpr (kWord)
      bits_ = kAll;
    else
      bits_.set();
  }
  void clear() { bits_ = Store{}; }

 private:
  static constexpr bool kWord = N <= 64;
  using Word = std::conditional_t<N <= 8, std::uint8_t, std::conditional_t<N <= 32, std::uint32_t, std::uint64_t>>;
  using Store = std::conditional_t<kWord, Word, std::bitset<static_cast<std::size_t>(N)>>;
  static constexpr Word kAll = static_cast<Word>(N >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << (N % 64)) - 1);
  Store bits_{};
};

}  // namespace explore
