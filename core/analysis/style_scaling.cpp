#include "core/analysis/style_scaling.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace ks {

bool is_log_scaled(int k) {
  const int phi = k + 1;
  return (phi >= 69 && phi <= 80) || (phi >= 81 && phi <= 100) || phi == 110;
}

namespace {

double transformed(double phi, int k, FeatureScaling scaling) {
  if (scaling == FeatureScaling::log_zscore && is_log_scaled(k))
    return std::log1p(std::max(phi, 0.0));
  return phi;
}

}  // namespace

Result<ZScoreStats> fit_zscore(std::span<const LmaFeatures* const> library,
                               FeatureScaling scaling) {
  ZScoreStats st;
  st.scaling = scaling;
  // Two passes in double (mean, then squared deviations): one-pass sums lose the spread of
  // near-constant measurements such as a pelvis height over 54,000 windows.
  std::array<double, kLmaFeatureCount> sum{};
  for (size_t c = 0; c < library.size(); ++c) {
    const LmaFeatures* f = library[c];
    if (!f || f->values.size() != static_cast<size_t>(f->rows()) * kLmaFeatureCount) {
      return Error{"clip " + std::to_string(c) + " of the library has no valid feature matrix"};
    }
    for (int r = 0; r < f->rows(); ++r) {
      for (int k = 0; k < kLmaFeatureCount; ++k) {
        const double v = f->at(r, k);
        if (!std::isfinite(v)) {
          return Error{"clip " + std::to_string(c) + ", window " + std::to_string(r) + ": " +
                       lma_feature_name(k) + " is not finite"};
        }
        sum[k] += transformed(v, k, scaling);
      }
    }
    st.window_count += f->rows();
  }
  if (st.window_count == 0) return Error{"the library has no valid LMA window to fit z-scores on"};
  for (int k = 0; k < kLmaFeatureCount; ++k) st.mean[k] = sum[k] / st.window_count;
  std::array<double, kLmaFeatureCount> ss{};
  for (const LmaFeatures* f : library) {
    for (int r = 0; r < f->rows(); ++r) {
      for (int k = 0; k < kLmaFeatureCount; ++k) {
        const double d = transformed(f->at(r, k), k, scaling) - st.mean[k];
        ss[k] += d * d;
      }
    }
  }
  for (int k = 0; k < kLmaFeatureCount; ++k) {
    st.stddev[k] = std::sqrt(ss[k] / st.window_count);
    // A spread at rounding level is no spread: z-scores of pure noise would be unit-sized.
    if (st.stddev[k] <= 1e-12 * (1.0 + std::abs(st.mean[k]))) st.stddev[k] = 0.0;
  }
  return st;
}

double scale_feature(double phi, int k, const ZScoreStats& st) {
  if (st.scaling == FeatureScaling::raw) return phi;
  const double x = transformed(phi, k, st.scaling);
  return st.stddev[k] > 0.0 ? (x - st.mean[k]) / st.stddev[k] : 0.0;
}

}  // namespace ks
