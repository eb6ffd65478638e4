// Gap shares: defined only where the bootstrap and the denominator can carry them, never a sentinel.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "explore/eval/paired.h"

namespace explore {
namespace {

struct Rewards {
  std::vector<double> learned, heuristic, reference;
  std::vector<std::size_t> world;
};

/// `worlds` worlds of 2 instances; reference − heuristic is `gap` plus a spread of ±`noise`.
Rewards rewards(int worlds, double gap, double noise) {
  Rewards r;
  for (int w = 0; w < worlds; ++w)
    for (int k = 0; k < 2; ++k) {
      const double h = 0.3 + 0.01 * k, jitter = (w % 3 - 1) * noise;
      r.heuristic.push_back(h);
      r.reference.push_back(h + gap + jitter);
      r.learned.push_back(h + 0.5 * gap + 0.5 * jitter);
      r.world.push_back(static_cast<std::size_t>(w));
    }
  return r;
}

TEST(GapShare, IsDefinedWithAFiniteIntervalWhenTheGapIsClear) {
  const Rewards r = rewards(12, 0.2, 0.02);
  const GapShare g = gap_share(r.learned, r.heuristic, r.reference, r.world, 7);
  ASSERT_TRUE(g.defined) << g.why;
  EXPECT_EQ(g.unit, "world");
  EXPECT_EQ(g.units, 12);
  EXPECT_NEAR(g.share, 0.5, 1e-12);
  EXPECT_FALSE(g.low_unbounded || g.high_unbounded);
  EXPECT_TRUE(std::isfinite(g.low) && std::isfinite(g.high));
  EXPECT_LE(g.low, g.share);
  EXPECT_GE(g.high, g.share);
}

TEST(GapShare, IsNotDefinedBelowTenWorlds) {
  const Rewards r = rewards(9, 0.2, 0.02);
  const GapShare g = gap_share(r.learned, r.heuristic, r.reference, r.world, 7);
  EXPECT_FALSE(g.defined);
  EXPECT_NE(g.why.find("fewer than 10 worlds (9)"), std::string::npos) << g.why;
}

TEST(GapShare, IsNotDefinedWhenTheDenominatorsIntervalReachesZero) {
  // A mean gap above 0 whose paired CI over worlds still contains 0.
  const Rewards r = rewards(12, 0.01, 0.2);
  const GapShare g = gap_share(r.learned, r.heuristic, r.reference, r.world, 7);
  EXPECT_FALSE(g.defined);
  EXPECT_NE(g.why.find("is not above 0"), std::string::npos) << g.why;
}

}  // namespace
}  // namespace explore
