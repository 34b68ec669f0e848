#include "core/analysis/sliding_window_stats.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <string>

namespace ks {
namespace {

Status check_series(std::span<const double> x, int window, int min_window) {
  if (window < min_window) {
    return Error{"sliding window of " + std::to_string(window) + " frames: need at least " +
                 std::to_string(min_window)};
  }
  if (static_cast<size_t>(window) > x.size()) {
    return Error{"sliding window of " + std::to_string(window) + " frames is longer than the " +
                 std::to_string(x.size()) + "-frame series"};
  }
  for (size_t t = 0; t < x.size(); ++t) {
    if (!std::isfinite(x[t])) return Error{"series value " + std::to_string(t) + " is not finite"};
  }
  return Ok{};
}

// Monotonic deque of frame indices: the front is the extreme of the current window. `better`
// is strict, so among equal values the newest index survives, which keeps the deque short.
template <class Better>
std::vector<double> sliding_extreme(std::span<const double> x, int window, Better better) {
  const int n = static_cast<int>(x.size());
  std::vector<double> out(n - window + 1);
  std::deque<int> q;
  for (int t = 0; t < n; ++t) {
    while (!q.empty() && !better(x[q.back()], x[t])) q.pop_back();
    q.push_back(t);
    if (q.front() <= t - window) q.pop_front();
    if (t >= window - 1) out[t - window + 1] = x[q.front()];
  }
  return out;
}

}  // namespace

Result<SlidingStats> sliding_stats(std::span<const double> x, int window, StdEstimator estimator) {
  const bool sample = estimator == StdEstimator::sample;
  if (Status s = check_series(x, window, sample ? 2 : 1); !s) return s.error();
  const int n = static_cast<int>(x.size());
  const int count = n - window + 1;
  SlidingStats st;
  st.max = sliding_extreme(x, window, [](double a, double b) { return a > b; });
  st.min = sliding_extreme(x, window, [](double a, double b) { return a < b; });
  st.mean.resize(count);
  st.stddev.resize(count);
  // Sums of squares lose precision when the values sit far from their spread (a pelvis height
  // of 0.9 m varying by millimetres), and add/subtract updates drift. So every `window` windows
  // the sums are recomputed exactly around a new shift, the window's first value: O(1)
  // amortised per frame, errors relative to the local spread, and a constant stretch gives a
  // spread of exactly zero.
  const double denom = sample ? window - 1.0 : window;
  double shift = 0.0, sum = 0.0, sum_sq = 0.0;
  for (int k = 0; k < count; ++k) {
    if (k % window == 0) {
      shift = x[k];
      sum = sum_sq = 0.0;
      for (int t = k; t < k + window; ++t) {
        const double d = x[t] - shift;
        sum += d;
        sum_sq += d * d;
      }
    } else {
      const double in = x[k + window - 1] - shift, out = x[k - 1] - shift;
      sum += in - out;
      sum_sq += in * in - out * out;
    }
    const double mean = sum / window;
    st.mean[k] = mean + shift;
    st.stddev[k] = std::sqrt(std::max(0.0, sum_sq - sum * mean) / denom);
  }
  return st;
}

Result<std::vector<double>> sliding_sum(std::span<const double> x, int window) {
  if (Status s = check_series(x, window, 1); !s) return s.error();
  const int n = static_cast<int>(x.size());
  std::vector<double> out(n - window + 1);
  double sum = 0.0;
  for (int t = 0; t < n; ++t) {
    sum += x[t];
    if (t >= window) sum -= x[t - window];
    if (t >= window - 1) out[t - window + 1] = sum;
  }
  return out;
}

}  // namespace ks
