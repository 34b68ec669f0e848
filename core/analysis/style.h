#pragma once
// Style correlation between LMA windows (LMA_SPEC §6, §8): per-component Pearson r of scaled
// measurement vectors, mapped to [0, 1] and smoothed along the transition diagonal.
//
// Sections: per-clip style vectors, similarities for window pairs (candidates and the by-example
// policy), dense blocks (the heatmap), smoothing. The options and weights are in style_options.h.

#include <array>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "core/analysis/style_options.h"
#include "core/analysis/style_scaling.h"

namespace ks {

/// Centred, unit-norm scaled measurement vectors of every window of one clip, per component,
/// so that a Pearson r is one dot product. A constant sub-vector is stored as zeros, which gives
/// r = 0 against anything (C-33).
struct StyleVectors {
  /// Anchor frame of each row (as in LmaFeatures).
  std::vector<int> anchors;
  /// unit[c] is rows x N_c, one window per row.
  std::array<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>,
             kStyleComponentCount>
      unit;

  /// Number of windows.
  int rows() const { return static_cast<int>(anchors.size()); }
  /// Row of an anchor frame, or -1 when that frame has no valid window.
  int row_of_frame(int frame) const {
    if (anchors.empty() || frame < anchors.front() || frame > anchors.back()) return -1;
    return frame - anchors.front();
  }
};

/// Scales a clip's features with frozen statistics and builds its style vectors.
Result<StyleVectors> style_vectors(const LmaFeatures& features, const ZScoreStats& stats,
                                   const StyleOptions& options = {});

/// A transition between the window anchored at frame_a of clip A and frame_b of clip B.
struct WindowPair {
  /// Anchor frame in clip A.
  int frame_a = 0;
  /// Anchor frame in clip B.
  int frame_b = 0;
};

/// Per-component values for a list of window pairs (structure of arrays).
struct PairSimilarities {
  /// s[c][p] is component c of pair p.
  std::array<std::vector<double>, kStyleComponentCount> s;
};

/// Raw, unsmoothed Pearson r per component for each pair (to fit a minmax range). Fails when a
/// frame has no valid window.
Result<PairSimilarities> pair_correlations(const StyleVectors& a, const StyleVectors& b,
                                           std::span<const WindowPair> pairs);

/// Widens `range` to cover the correlations of `r` (from pair_correlations).
void extend_correlation_range(CorrelationRange& range, const PairSimilarities& r);

/// The four component similarities of each pair, mapped (C-32) and smoothed (C-34); taps that
/// fall outside either clip's valid windows are dropped and the rest renormalised. This is how
/// candidates get s_body, s_effort, s_shape, s_space.
Result<PairSimilarities> pair_similarities(const StyleVectors& a, const StyleVectors& b,
                                           std::span<const WindowPair> pairs,
                                           const StyleOptions& options = {});

/// The four component similarities of one window pair, e.g. an example clip's window (scored
/// with the library's frozen statistics) against a library window.
Result<std::array<double, kStyleComponentCount>> window_similarity(
    const StyleVectors& a, int frame_a, const StyleVectors& b, int frame_b,
    const StyleOptions& options = {});

/// Row-major matrix of doubles.
using StyleMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// Similarities of every window pair of two clips, per component: s[c](i, j) for row i of A and
/// row j of B, computed by one matrix product per component, then mapped and smoothed.
struct DenseStyleBlock {
  /// Anchor frames of the rows (clip A).
  std::vector<int> anchors_a;
  /// Anchor frames of the columns (clip B).
  std::vector<int> anchors_b;
  /// One rows_a x rows_b matrix per component.
  std::array<StyleMatrix, kStyleComponentCount> s;
};

/// A rectangle of anchor frames (inclusive); -1 means the clip's first or last valid anchor.
/// A heatmap of two long clips asks for the part on screen: the whole block of two 3,600-frame
/// clips would take 4 x 3,566^2 doubles (400 MB).
struct StyleBlockRange {
  /// First anchor frame of clip A.
  int a_first = -1;
  /// Last anchor frame of clip A.
  int a_last = -1;
  /// First anchor frame of clip B.
  int b_first = -1;
  /// Last anchor frame of clip B.
  int b_last = -1;
};

/// The dense block of two clips, or of a rectangle of it. Smoothing reads the taps outside the
/// rectangle, so a rectangle equals the same cells of the whole block. Fails for an empty or
/// out-of-range rectangle.
Result<DenseStyleBlock> dense_similarity(const StyleVectors& a, const StyleVectors& b,
                                         const StyleOptions& options = {},
                                         const StyleBlockRange& range = {});

/// Normalised Gaussian taps g_-T..g_T for sigma (T = ceil(3 sigma)).
std::vector<double> gaussian_taps(double sigma);

/// Smooths a similarity matrix along the chosen axis; NaN cells are invalid taps, skipped and
/// renormalised over (and stay NaN themselves).
StyleMatrix smooth_similarity(const StyleMatrix& s, StyleSmoothing axis, double sigma);

}  // namespace ks
