#pragma once
// The style stage of a library analysis: LMA features of every clip, frozen z-score statistics
// over all of them, per-clip style vectors, and the four component similarities at every
// candidate transition (DESIGN "Data flow", LMA_SPEC §12 steps 2-5).

#include <span>
#include <vector>

#include "core/analysis/candidates.h"
#include "core/analysis/style.h"
#include "core/jobs/progress.h"
#include "core/jobs/thread_pool.h"

namespace ks {

/// What the style stage computes and where it runs.
struct StyleLibraryOptions {
  /// Feature choices (C-02 .. C-27).
  LmaOptions lma;
  /// Feature scaling before correlation (C-31).
  FeatureScaling scaling = FeatureScaling::zscore;
  /// Correlation choices (C-30, C-32, C-34).
  StyleOptions style;
  /// Pool that runs the clips and candidate batches; nullptr means shared_thread_pool().
  ThreadPool* pool = nullptr;
  /// Checked between clips and batches; when set, the stage stops with an error.
  const CancelFlag* cancel = nullptr;
};

/// Everything the style stage keeps per library.
struct LibraryStyle {
  /// Raw features of every clip, in library order.
  std::vector<LmaFeatures> features;
  /// The frozen statistics; example clips are scored with them later.
  ZScoreStats stats;
  /// Style vectors of every clip, in library order.
  std::vector<StyleVectors> vectors;
  /// Wall seconds spent on features, statistics and vectors.
  double seconds = 0.0;
};

/// Features, statistics and vectors of a library. Fails (naming the clip) when a clip is too
/// short for one window or invalid, or when cancelled.
Result<LibraryStyle> analyze_library_style(std::span<const CanonicalMotion> clips,
                                           const StyleLibraryOptions& options = {});

/// Scores a clip outside the library (e.g. the by-example input) with the library's frozen
/// statistics.
Result<StyleVectors> score_example(const CanonicalMotion& clip, const LibraryStyle& library,
                                   const StyleLibraryOptions& options = {});

/// Fills s_body, s_effort, s_shape and s_space of every row of `table` (mapped and smoothed,
/// LMA_SPEC §8) from the clips' style vectors; clip indices are positions in `vectors`. Fails
/// without touching the table when a row names an unknown clip or a frame without a window.
Status fill_style_columns(CandidateTable& table, std::span<const StyleVectors> vectors,
                          const StyleLibraryOptions& options = {});

/// Style vectors of every clip's windows: LMA features and frozen-statistics scaling per clip,
/// one clip per item on options.pool (shared pool when null); the result does not depend on the
/// thread count. Fails, naming the clip, when one is too short or invalid.
Result<std::vector<StyleVectors>> library_style_vectors(std::span<const CanonicalMotion> clips,
                                                        const ZScoreStats& stats,
                                                        const StyleLibraryOptions& options = {});

}  // namespace ks
