#pragma once
// Feature scaling before style correlation (LMA_SPEC §7, C-31): dataset z-scores of every
// measurement, frozen with the library so that a clip outside it (a by-example input) is scored
// on the same scale.

#include <array>
#include <cstdint>
#include <span>

#include "core/analysis/lma_features.h"

namespace ks {

/// How raw measurements are scaled before correlation (C-31).
enum class FeatureScaling {
  /// z-score every measurement over all valid windows of the library (the default).
  zscore,
  /// log(1 + x) on the heavy-tailed entries (accelerations and jerk phi69-80, volumes phi81-100
  /// and phi110), then z-score.
  log_zscore,
  /// No scaling (literal mode for reproduction experiments; Pearson is then dominated by the
  /// largest entries, see LMA_SPEC §7).
  raw,
};

/// Frozen per-measurement statistics of a library: a plain value that is stored with the
/// analysis and reused for every clip scored later.
struct ZScoreStats {
  /// Scaling the statistics were fitted for.
  FeatureScaling scaling = FeatureScaling::zscore;
  /// Mean of each (possibly log-transformed) measurement over the library's windows.
  std::array<double, kLmaFeatureCount> mean{};
  /// Population standard deviation of each measurement; 0 marks a measurement that never varies,
  /// whose z-score is then 0.
  std::array<double, kLmaFeatureCount> stddev{};
  /// Number of windows the statistics were pooled over.
  std::int64_t window_count = 0;
};

/// True for the measurements that `log_zscore` log-transforms (k is 0-based).
bool is_log_scaled(int k);

/// Pools every valid window of every clip of a library. Fails for an empty library or a
/// non-finite measurement.
Result<ZScoreStats> fit_zscore(std::span<const LmaFeatures* const> library,
                               FeatureScaling scaling = FeatureScaling::zscore);

/// Scaled value of measurement k (0-based) under frozen statistics.
double scale_feature(double phi, int k, const ZScoreStats& stats);

}  // namespace ks
