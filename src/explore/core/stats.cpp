#include "explore/core/stats.h"

#include <boost/math/distributions/students_t.hpp>
#include <cmath>

namespace explore {

MeanCI mean_ci95(const std::vector<double>& samples) {
  MeanCI out;
  out.n = static_cast<int>(samples.size());
  if (samples.empty()) return out;
  double sum = 0.0;
  for (double s : samples) sum += s;
  out.mean = sum / out.n;
  out.low = out.high = out.mean;
  if (out.n < 2) return out;
  double ss = 0.0;
  for (double s : samples) ss += (s - out.mean) * (s - out.mean);
  const double sd = std::sqrt(ss / (out.n - 1));
  const boost::math::students_t dist(out.n - 1);
  const double t = boost::math::quantile(boost::math::complement(dist, 0.025));
  const double half = t * sd / std::sqrt(static_cast<double>(out.n));
  out.low = out.mean - half;
  out.high = out.mean + half;
  return out;
}

}  // namespace explore
