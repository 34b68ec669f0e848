#pragma once
// Choices of the style correlation (LMA_SPEC §6, §8) and the weights that combine its four
// components into S: plain values, shared by the analysis, the graph, the heatmap and the
// metrics without the style vectors' matrices (style.h).

#include <array>

#include "core/base/result.h"

namespace ks {

/// Number of LMA components.
inline constexpr int kStyleComponentCount = 4;

/// The four LMA components, in the order every per-component array uses.
enum class StyleComponent { body = 0, effort = 1, shape = 2, space = 3 };

/// Column ranges of the components over phi (C-30): component c covers 0-based columns
/// begin[c] .. begin[c + 1] - 1.
struct ComponentLayout {
  /// Start column of each component, then the end; the default is LMA_SPEC §6 (BODY phi1-44,
  /// EFFORT phi45-80, SHAPE phi81-107, SPACE phi108-114). {0, 48, 80, 107, 114} is [A15']'s.
  std::array<int, kStyleComponentCount + 1> begin = {0, 44, 80, 107, 114};
};

/// How a correlation r in [-1, 1] becomes a similarity s in [0, 1] (C-32).
enum class SimilarityMapping {
  /// s = (r + 1) / 2 (the default).
  half_plus_one,
  /// s = (r - r_min) / (r_max - r_min) over a fitted range, clamped to [0, 1].
  minmax,
  /// s = max(r, 0).
  clip,
};

/// Along which axis of the (i, j) grid the similarities are smoothed (C-34).
enum class StyleSmoothing {
  /// Along the transition diagonal (i + k, j + k) (the default).
  diagonal,
  /// Along j for a fixed i.
  row,
  /// No smoothing.
  none,
};

/// Per-component correlation range of a dataset, for SimilarityMapping::minmax.
struct CorrelationRange {
  /// Smallest r of each component over the computed pairs.
  std::array<double, kStyleComponentCount> min = {1.0, 1.0, 1.0, 1.0};
  /// Largest r of each component over the computed pairs.
  std::array<double, kStyleComponentCount> max = {-1.0, -1.0, -1.0, -1.0};
};

/// Choices of the correlation stage; every default is LMA_SPEC's.
struct StyleOptions {
  /// Component boundaries (C-30).
  ComponentLayout layout;
  /// r -> s mapping (C-32).
  SimilarityMapping mapping = SimilarityMapping::half_plus_one;
  /// Fitted range for the minmax mapping (ignored otherwise).
  CorrelationRange range;
  /// Smoothing axis (C-34).
  StyleSmoothing smoothing = StyleSmoothing::diagonal;
  /// Gaussian sigma in windows (sigma^2 = 1 in [S17]; fps/30 in C-04's no-resampling mode); taps
  /// reach +-ceil(3 sigma).
  double sigma = 1.0;
};

/// Checks a layout, mapping range and sigma.
Status validate_style_options(const StyleOptions& options);

/// User weights of the four components (default equal): the one model of the style weights,
/// held by the graph's parameters, the heatmap and the metrics alike.
struct StyleWeights {
  /// Weight of BODY, EFFORT, SHAPE, SPACE (indexed by StyleComponent), each ≥ 0. The 27-feature
  /// ablation "LMA MG*" (C-35) drops SPACE by giving it weight 0 (see used_style_weights).
  std::array<double, kStyleComponentCount> w = {0.25, 0.25, 0.25, 0.25};

  /// The weight of one component.
  double& operator[](StyleComponent c) { return w[static_cast<int>(c)]; }
  /// The weight of one component.
  double operator[](StyleComponent c) const { return w[static_cast<int>(c)]; }
  /// Whether both hold the same four weights.
  bool operator==(const StyleWeights&) const = default;
};

/// S = Σ_c w_c s_c / Σ_c w_c over the components with a non-zero weight (so a NaN s_c of an
/// unused component does not make S NaN); 0 when every weight is 0.
double combined_similarity(const std::array<double, kStyleComponentCount>& s,
                           const StyleWeights& weights);

}  // namespace ks
