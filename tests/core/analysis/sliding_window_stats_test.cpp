#include "core/analysis/sliding_window_stats.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

using namespace ks;

TEST_CASE("invalid series and windows are rejected") {
  const std::vector<double> x = {1.0, 2.0, 3.0};
  CHECK_FALSE(sliding_stats(x, 0).ok());
  CHECK_FALSE(sliding_stats(x, -3).ok());
  CHECK_FALSE(sliding_stats(x, 4).ok());
  CHECK_FALSE(sliding_stats(std::vector<double>{}, 1).ok());
  CHECK_FALSE(sliding_stats(x, 1, StdEstimator::sample).ok());
  CHECK_FALSE(sliding_sum(x, 4).ok());
  const std::vector<double> bad = {1.0, std::numeric_limits<double>::quiet_NaN(), 3.0};
  CHECK_FALSE(sliding_stats(bad, 2).ok());
  CHECK_FALSE(sliding_sum(bad, 2).ok());
  const std::vector<double> inf = {1.0, std::numeric_limits<double>::infinity()};
  CHECK_FALSE(sliding_stats(inf, 1).ok());
}

TEST_CASE("hand-computed window of three") {
  // Windows {1,5,3} and {5,3,-1}: max 5 and 5, min 1 and -1, mean 3 and 7/3.
  const std::vector<double> x = {1.0, 5.0, 3.0, -1.0};
  auto st = sliding_stats(x, 3);
  REQUIRE(st.ok());
  REQUIRE(st->max.size() == 2);
  CHECK(st->max[0] == 5.0);
  CHECK(st->max[1] == 5.0);
  CHECK(st->min[0] == 1.0);
  CHECK(st->min[1] == -1.0);
  CHECK(st->mean[0] == doctest::Approx(3.0));
  CHECK(st->mean[1] == doctest::Approx(7.0 / 3.0));
  // {1,5,3}: deviations -2, 2, 0 -> variance 8/3.
  CHECK(st->stddev[0] == doctest::Approx(std::sqrt(8.0 / 3.0)));
  // {5,3,-1}: mean 7/3, deviations 8/3, 2/3, -10/3 -> (64 + 4 + 100) / 27 = 168/27.
  CHECK(st->stddev[1] == doctest::Approx(std::sqrt(168.0 / 27.0)));
  auto sample = sliding_stats(x, 3, StdEstimator::sample);
  REQUIRE(sample.ok());
  CHECK(sample->stddev[0] == doctest::Approx(2.0));  // 8 / 2
  auto sum = sliding_sum(x, 2);
  REQUIRE(sum.ok());
  CHECK(*sum == std::vector<double>{6.0, 8.0, 2.0});
}

TEST_CASE("a constant series far from zero has exactly zero spread") {
  const std::vector<double> x(100, 1234.5678);
  auto st = sliding_stats(x, 35);
  REQUIRE(st.ok());
  for (double s : st->stddev) CHECK(s == 0.0);
  for (double m : st->mean) CHECK(m == 1234.5678);
}

// Brute-force statistics of one window, in the most direct form.
static void naive(const std::vector<double>& x, int start, int w, double& mx, double& mn,
                  double& mean, double& sd) {
  mx = *std::max_element(x.begin() + start, x.begin() + start + w);
  mn = *std::min_element(x.begin() + start, x.begin() + start + w);
  double s = 0.0;
  for (int t = start; t < start + w; ++t) s += x[t];
  mean = s / w;
  double ss = 0.0;
  for (int t = start; t < start + w; ++t) ss += (x[t] - mean) * (x[t] - mean);
  sd = std::sqrt(ss / w);
}

TEST_CASE("sliding statistics equal a naive per-window recomputation on random data") {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 40 + trial * 37;
    const int w = 1 + trial % 5 * 8 + (trial % 2);  // 1 .. 34, odd and even
    std::vector<double> x(n);
    // Offset, trend and ties (rounded values) exercise the shift, the running sums and the
    // deque's handling of equal values.
    for (int t = 0; t < n; ++t) x[t] = 50.0 + 0.01 * t + std::round(noise(rng) * 4.0) / 4.0;
    auto st = sliding_stats(x, std::min(w, n));
    REQUIRE(st.ok());
    const int ww = std::min(w, n);
    REQUIRE(st->max.size() == static_cast<size_t>(n - ww + 1));
    for (int k = 0; k + ww <= n; ++k) {
      double mx, mn, mean, sd;
      naive(x, k, ww, mx, mn, mean, sd);
      CHECK(st->max[k] == mx);
      CHECK(st->min[k] == mn);
      CHECK(st->mean[k] == doctest::Approx(mean).epsilon(1e-12));
      CHECK(std::abs(st->stddev[k] - sd) <= 1e-9);
    }
  }
}
