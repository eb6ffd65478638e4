// traverse_ray (Amanatides–Woo) against a brute-force reference: for every cell of the grid, the exact
// parameter interval where the segment lies inside the cell's box (slab method); the cells with an
// intersection longer than 1e-9, sorted by entry parameter, are the cells the traversal must visit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "explore/core/rng.h"
#include "explore/sensor/traversal.h"
#include "test_util.h"

namespace {

using explore::GridGeometry;
using Cells = std::vector<std::pair<int, int>>;
using explore_test::kPi;

Cells traversal(const GridGeometry& g, double x, double y, double dx, double dy, double length) {
  Cells out;
  explore::traverse_ray(g, x, y, dx, dy, length, [&](int cx, int cy) {
    out.emplace_back(cx, cy);
    return out.size() < 100000;  // guard against a runaway loop
  });
  return out;
}

/// Segment (x, y) + t·(dx, dy), t ∈ [0, length], clipped against every cell box.
Cells brute_force(const GridGeometry& g, double x, double y, double dx, double dy, double length) {
  struct Hit {
    double t0;
    int cx, cy;
  };
  std::vector<Hit> hits;
  auto clip = [](double p, double d, double lo, double hi, double& t0, double& t1) {
    if (d == 0) {
      if (p < lo || p > hi) t1 = -1;  // parallel and outside the slab: empty
      return;
    }
    double a = (lo - p) / d, b = (hi - p) / d;
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  };
  for (int cy = 0; cy < g.height; ++cy)
    for (int cx = 0; cx < g.width; ++cx) {
      double t0 = 0, t1 = length;
      clip(x, dx, g.origin_x + cx * g.resolution, g.origin_x + (cx + 1) * g.resolution, t0, t1);
      clip(y, dy, g.origin_y + cy * g.resolution, g.origin_y + (cy + 1) * g.resolution, t0, t1);
      if (t1 - t0 > 1e-9) hits.push_back({t0, cx, cy});
    }
  std::sort(hits.begin(), hits.end(), [](const Hit& a, const Hit& b) { return a.t0 < b.t0; });
  Cells out;
  for (const auto& h : hits) out.emplace_back(h.cx, h.cy);
  return out;
}

GridGeometry random_geometry(explore::Rng& rng) {
  GridGeometry g;
  g.width = static_cast<int>(rng.integer(3, 60));
  g.height = static_cast<int>(rng.integer(3, 60));
  g.resolution = rng.uniform(0.05, 2.5);
  g.origin_x = rng.uniform(-50, 50);
  g.origin_y = rng.uniform(-50, 50);
  return g;
}

/// A metric point inside a random cell, at least 5% of a cell away from every cell border.
void random_start(const GridGeometry& g, explore::Rng& rng, double& x, double& y) {
  const double gx = static_cast<double>(rng.integer(0, g.width - 1)) + rng.uniform(0.05, 0.95);
  const double gy = static_cast<double>(rng.integer(0, g.height - 1)) + rng.uniform(0.05, 0.95);
  x = g.origin_x + gx * g.resolution;
  y = g.origin_y + gy * g.resolution;
}

TEST(Traversal, MatchesBruteForceOnRandomRays) {
  explore::Rng rng(20240611);
  int stopped_by_length = 0, reached_border = 0;
  for (int i = 0; i < 500; ++i) {
    const GridGeometry g = random_geometry(rng);
    double x, y;
    random_start(g, rng, x, y);
    const double angle = rng.uniform(-kPi, kPi);
    const double dx = std::cos(angle), dy = std::sin(angle);
    const double diagonal = std::hypot(g.extent_x(), g.extent_y());
    const double length = rng.uniform(0.0, 1.2) * diagonal;
    const Cells expected = brute_force(g, x, y, dx, dy, length);
    const Cells got = traversal(g, x, y, dx, dy, length);
    ASSERT_FALSE(expected.empty());
    ASSERT_EQ(got, expected) << "ray " << i << ": start (" << x << ", " << y << ") angle " << angle << " length "
                             << length << " in " << g.width << "x" << g.height << " res " << g.resolution << " origin ("
                             << g.origin_x << ", " << g.origin_y << ")";
    // Classify how the ray ended, to make sure both stopping rules were exercised.
    const double end_x = x + length * dx, end_y = y + length * dy;
    int ecx, ecy;
    if (g.cell_of(end_x, end_y, ecx, ecy)) {
      ++stopped_by_length;
    } else {
      ++reached_border;
    }
  }
  EXPECT_GT(stopped_by_length, 50);
  EXPECT_GT(reached_border, 50);
}

TEST(Traversal, RaysPassingCloseToCellCorners) {
  // Near-ties between the next x and y crossings decide which of two diagonal neighbours is visited;
  // aim rays to miss a grid corner by 1e-7 .. 1e-3 cells (log-uniform).
  explore::Rng rng(4242);
  for (int i = 0; i < 300; ++i) {
    const GridGeometry g = random_geometry(rng);
    double x, y;
    random_start(g, rng, x, y);
    const double kx = static_cast<double>(rng.integer(1, g.width - 1));
    const double ky = static_cast<double>(rng.integer(1, g.height - 1));
    const double gx = g.to_grid_x(x), gy = g.to_grid_y(y);
    double ux = kx - gx, uy = ky - gy;
    const double dist = std::hypot(ux, uy);
    if (dist < 1.0) continue;
    ux /= dist, uy /= dist;
    const double miss = std::exp(rng.uniform(std::log(1e-7), std::log(1e-3))) * (rng.bernoulli(0.5) ? 1 : -1);
    // Aim at the corner shifted by `miss` cells perpendicular to the ray.
    double dx = kx - uy * miss - gx, dy = ky + ux * miss - gy;
    const double n = std::hypot(dx, dy);
    dx /= n, dy /= n;
    const double length = (dist + rng.uniform(0.5, 5.0)) * g.resolution;
    const Cells expected = brute_force(g, x, y, dx, dy, length);
    ASSERT_EQ(traversal(g, x, y, dx, dy, length), expected)
        << "ray " << i << " passing corner (" << kx << ", " << ky << ") at " << miss << " cells";
  }
}

TEST(Traversal, AxisAlignedAndZeroComponentRays) {
  explore::Rng rng(77);
  const double dirs[][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, -0.0}, {-0.0, -1}};
  for (int i = 0; i < 60; ++i) {
    const GridGeometry g = random_geometry(rng);
    double x, y;
    random_start(g, rng, x, y);
    for (const auto& d : dirs) {
      const double length = rng.uniform(0.0, 1.2) * std::max(g.extent_x(), g.extent_y());
      const Cells expected = brute_force(g, x, y, d[0], d[1], length);
      const Cells got = traversal(g, x, y, d[0], d[1], length);
      ASSERT_EQ(got, expected) << "direction (" << d[0] << ", " << d[1] << ") from (" << x << ", " << y << ")";
      // An axis-aligned ray stays in its row or column.
      for (const auto& [cx, cy] : got) {
        if (d[1] == 0) {
          EXPECT_EQ(cy, got.front().second);
        }
        if (d[0] == 0) {
          EXPECT_EQ(cx, got.front().first);
        }
      }
    }
  }
}

TEST(Traversal, HandCheckedRowAndLengthLimit) {
  GridGeometry g;
  g.width = 10;
  g.height = 4;
  g.resolution = 0.5;
  g.origin_x = -1.0;
  g.origin_y = 2.0;
  // Start in cell (1, 2) (x = -1 + 1.3·0.5, y = 2 + 2.5·0.5), going +x for 1.6 m = 3.2 cells: the ray ends
  // at grid x 4.5, in cell 4.
  const Cells got = traversal(g, -1.0 + 1.3 * 0.5, 2.0 + 2.5 * 0.5, 1.0, 0.0, 1.6);
  const Cells expected = {{1, 2}, {2, 2}, {3, 2}, {4, 2}};
  EXPECT_EQ(got, expected);
  // Long enough to leave the grid: stops at the border cell 9.
  const Cells to_border = traversal(g, -1.0 + 1.3 * 0.5, 2.0 + 2.5 * 0.5, 1.0, 0.0, 100.0);
  ASSERT_EQ(to_border.size(), 9u);
  EXPECT_EQ(to_border.back(), std::make_pair(9, 2));
  // Zero length: just the start cell.
  EXPECT_EQ(traversal(g, -1.0 + 1.3 * 0.5, 2.0 + 2.5 * 0.5, 0.6, 0.8, 0.0), (Cells{{1, 2}}));
}

TEST(Traversal, StartOutsideGridVisitsNothingAndVisitorCanStop) {
  GridGeometry g;
  g.width = g.height = 8;
  EXPECT_TRUE(traversal(g, -0.5, 3.5, 1.0, 0.0, 20.0).empty());
  EXPECT_TRUE(traversal(g, 3.5, 8.5, 0.0, -1.0, 20.0).empty());
  int visited = 0;
  explore::traverse_ray(g, 0.5, 0.5, 1.0, 0.0, 100.0, [&](int, int) { return ++visited < 3; });
  EXPECT_EQ(visited, 3);
}

}  // namespace
