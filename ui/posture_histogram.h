#pragma once
// The Posture slider's histogram: how the candidate transitions' P spreads under the chosen
// normalisation, with the slider's line on it, so a user sees which cuts T_MG keeps (issue 14,
// point 8). The counts come from core (posture_histogram) and are kept until the library or the
// normalisation changes.

#include <cstdint>
#include <vector>

#include "core/graph/motion_graph.h"

namespace ks::ui {

/// The histogram drawn under the Posture slider, recounted only when its inputs change.
struct PostureHistogram {
  /// The library counted (nullptr: nothing counted yet).
  const GraphLibrary* library = nullptr;
  /// The normalisation the counts are in.
  PostureNormalisation normalisation = PostureNormalisation::paper;
  /// P_ref of the robust normalisation for that library.
  double reference = 1.0;
  /// The histogram's left edge: the analysis floor in the chosen normalisation (its right edge
  /// is 1); also the Posture slider's lowest value.
  double lo = 0.5;
  /// Candidates per bin (kPostureHistogramBins equal bins over [lo, 1]).
  std::vector<int64_t> counts;
};

/// Bins of the histogram.
inline constexpr int kPostureHistogramBins = 40;

/// Recounts `h` when `library`, `normalisation` or `floor` (the analysis's lowest paper P)
/// differ from what it counted.
void update_posture_histogram(PostureHistogram& h, const GraphLibrary& library,
                              PostureNormalisation normalisation, double floor);

/// The share of counted candidates at or above `threshold` (0 without counts); the bin holding
/// the threshold counts in proportion to the part of it above the threshold.
double share_at_or_above(const PostureHistogram& h, double threshold);

/// Draws the histogram (bar heights on a log scale) with a vertical line at `threshold`, full
/// width and a few lines high.
void draw_posture_histogram(const PostureHistogram& h, double threshold);

}  // namespace ks::ui
