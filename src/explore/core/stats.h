#pragma once
// Summary statistics for per-episode results.
#include <utility>
#include <vector>

namespace explore {

struct MeanCI {
  double mean = 0.0;
  double low = 0.0;   ///< lower end of the 95% confidence interval of the mean
  double high = 0.0;  ///< upper end
  int n = 0;
};

/// Mean with a two-sided 95% confidence interval from Student's t distribution (n - 1 degrees of
/// freedom): mean ± t_{0.975, n-1} · s / sqrt(n). With one sample the interval is [mean, mean].
MeanCI mean_ci95(const std::vector<double>& samples);

}  // namespace explore
