// MetricBits (episode/metric_bits.h): the per-node record of which cached gains are current behaves the
// same for any number of metrics, in a byte, a word or a std::bitset past 64, so the registry of
// metrics has no cap.
#include "explore/episode/metric_bits.h"

#include <gtest/gtest.h>

namespace {

template <int N>
void check_bits() {
  explore::MetricBits<N> b;
  EXPECT_FALSE(b.any());
  EXPECT_FALSE(b.all());
  for (int k = 0; k < N; ++k) {
    EXPECT_FALSE(b.test(k)) << N << " " << k;
    b.set(k);
    EXPECT_TRUE(b.test(k)) << N << " " << k;
    EXPECT_TRUE(b.any());
    EXPECT_EQ(b.all(), k == N - 1) << N << " " << k;  // all only once the last bit is set
    if (k + 1 < N) {
      EXPECT_FALSE(b.test(k + 1));
    }
  }
  b.clear();
  EXPECT_FALSE(b.any());
  b.set_all();
  EXPECT_TRUE(b.all());
  for (int k = 0; k < N; ++k) EXPECT_TRUE(b.test(k));
  explore::MetricBits<N> one;
  one.set(N - 1);  // the highest bit alone is not all, and is not lost to a narrow word
  EXPECT_TRUE(one.any());
  EXPECT_TRUE(one.test(N - 1));
  EXPECT_EQ(one.all(), N == 1);
}

TEST(MetricBits, EveryWidthTellsCurrentBitsTheSame) {
  check_bits<1>();
  check_bits<6>();
  check_bits<8>();
  check_bits<9>();
  check_bits<32>();
  check_bits<33>();
  check_bits<64>();
  check_bits<65>();
  check_bits<130>();
  static_assert(sizeof(explore::MetricBits<8>) == 1, "today's metrics: a byte per node");
}

}  // namespace
