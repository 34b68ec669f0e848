#pragma once
// Sliding-window statistics of a per-frame series in O(1) per frame (LMA_SPEC §3.3): max and min
// with monotonic deques, mean and standard deviation with running sums in double.

#include <span>
#include <vector>

#include "core/base/result.h"

namespace ks {

/// Which standard deviation a window reports (LMA_SPEC C-10).
enum class StdEstimator {
  /// Divide by the window length (the default).
  population,
  /// Divide by the window length minus one.
  sample,
};

/// Statistics of every full window of a series. Entry k describes frames k .. k + window - 1,
/// so a centred window of half-width h has its anchor at frame k + h.
struct SlidingStats {
  /// Maximum over each window.
  std::vector<double> max;
  /// Minimum over each window.
  std::vector<double> min;
  /// Arithmetic mean over each window.
  std::vector<double> mean;
  /// Standard deviation over each window, by the requested estimator.
  std::vector<double> stddev;
};

/// Max, min, mean and standard deviation of every full window of `x`. Fails when the window is
/// shorter than 1 (2 for the sample estimator) or longer than the series, or a value is not
/// finite (a NaN would silently break the deque ordering).
Result<SlidingStats> sliding_stats(std::span<const double> x, int window,
                                   StdEstimator estimator = StdEstimator::population);

/// Sum of every full window of `x` (entry k sums x[k .. k + window - 1]); same checks as above.
Result<std::vector<double>> sliding_sum(std::span<const double> x, int window);

}  // namespace ks
