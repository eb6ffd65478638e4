// mean_ci95: mean ± t_{0.975, n−1} · s / √n.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "explore/core/stats.h"

namespace {

TEST(Stats, OneToFive) {
  // mean 3, s = √2.5 = 1.581139, t_{0.975,4} = 2.776445, half-width = 2.776445 · 1.581139 / √5 = 1.963243.
  const explore::MeanCI m = explore::mean_ci95({1, 2, 3, 4, 5});
  EXPECT_EQ(m.n, 5);
  EXPECT_DOUBLE_EQ(m.mean, 3.0);
  EXPECT_NEAR(m.high - m.mean, 1.963243, 1e-6);
  EXPECT_NEAR(m.mean - m.low, 1.963243, 1e-6);
  EXPECT_NEAR(m.high - m.mean, 2.776445 * std::sqrt(2.5) / std::sqrt(5.0), 1e-6);
}

TEST(Stats, TwoSamplesUseTWithOneDegreeOfFreedom) {
  // {2, 4}: mean 3, s = √2, t_{0.975,1} = 12.706205, half-width = 12.706205 · √2 / √2 = 12.706205.
  const explore::MeanCI m = explore::mean_ci95({2, 4});
  EXPECT_EQ(m.n, 2);
  EXPECT_DOUBLE_EQ(m.mean, 3.0);
  EXPECT_NEAR(m.low, 3.0 - 12.706205, 1e-6);
  EXPECT_NEAR(m.high, 3.0 + 12.706205, 1e-6);
}

TEST(Stats, LargerSampleAndShiftInvariance) {
  // 10 samples 0..9: mean 4.5, s = √(82.5 / 9) = 3.0276504, t_{0.975,9} = 2.2621572,
  // half-width = 2.2621572 · 3.0276504 / √10 = 2.1658506.
  std::vector<double> xs;
  for (int i = 0; i < 10; ++i) xs.push_back(i);
  const explore::MeanCI m = explore::mean_ci95(xs);
  EXPECT_DOUBLE_EQ(m.mean, 4.5);
  EXPECT_NEAR(m.high - m.mean, 2.1658506, 1e-6);
  for (double& x : xs) x += 100.0;
  const explore::MeanCI shifted = explore::mean_ci95(xs);
  EXPECT_NEAR(shifted.mean, 104.5, 1e-12);
  EXPECT_NEAR(shifted.high - shifted.mean, 2.1658506, 1e-6);
}

TEST(Stats, ConstantSamplesHaveZeroWidth) {
  const explore::MeanCI m = explore::mean_ci95({0.25, 0.25, 0.25, 0.25});
  EXPECT_DOUBLE_EQ(m.mean, 0.25);
  EXPECT_DOUBLE_EQ(m.low, 0.25);
  EXPECT_DOUBLE_EQ(m.high, 0.25);
}

TEST(Stats, OneSampleIsDegenerate) {
  const explore::MeanCI m = explore::mean_ci95({0.7});
  EXPECT_EQ(m.n, 1);
  EXPECT_DOUBLE_EQ(m.mean, 0.7);
  EXPECT_DOUBLE_EQ(m.low, 0.7);
  EXPECT_DOUBLE_EQ(m.high, 0.7);
}

TEST(Stats, NoSamples) {
  const explore::MeanCI m = explore::mean_ci95({});
  EXPECT_EQ(m.n, 0);
  EXPECT_FALSE(std::isnan(m.mean));
  EXPECT_EQ(m.low, m.mean);
  EXPECT_EQ(m.high, m.mean);
}

}  // namespace
