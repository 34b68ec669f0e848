#pragma once
// What the guided policies (`example`, `global`) read besides the graph: the style vectors of
// every window of every library clip, and optionally an example clip (LMA_SPEC §10.3, C-44)
// with its style vectors scored on the library's frozen z-score statistics.
//
// Sections: the guide, building it, similarities between a guide window and a library window.
//
// Example frames: dance frame t is matched with the example's window anchored at t + 17 (its
// first anchor), clamped to the example's valid anchors (17 … N − 18 at 30 fps): dance frame 0 is
// the example's first window and the dance keeps pace with the example from there, without a
// lag; a dance longer than the example keeps following its last window.

#include <optional>
#include <span>
#include <vector>

#include "core/analysis/style.h"
#include "core/analysis/style_library.h"
#include "core/base/result.h"
#include "core/graph/motion_graph.h"
#include "core/motion/canonical_motion.h"

namespace ks {

/// Guidance data of the `example` and `global` policies, as plain values. The library motions
/// are not copied: `library_motions` must outlive every policy run that reads the guide.
struct StyleGuide {
  /// Style vectors of every library clip, in library (graph) order.
  std::vector<StyleVectors> library;
  /// Canonical joints of every library clip (MG's example score P needs them; may be empty for
  /// the LMA methods).
  std::span<const CanonicalMotion> library_motions;
  /// The example's style vectors, scored with the library's frozen statistics (the LMA methods
  /// and `global` need them when an example is given).
  std::optional<StyleVectors> example;
  /// The example's canonical joints (30 fps; mg's example score needs them; frame_count 0 when
  /// not given).
  CanonicalMotion example_motion;
  /// Smallest posture distance over the library's window pairs, m² (P = 1 − d̂, LMA_SPEC §9.3).
  double distance_min = 0.0;
  /// Largest posture distance over the library's window pairs, m².
  double distance_max = 0.0;
  /// Correlation choices the vectors were made with (mapping, smoothing of S).
  StyleOptions style;
  /// The take each clip was made from, as an index: a clip and its mirrored copy share one, so
  /// the movement-normalised style (core/analysis/style_residual.h) does not take one for the
  /// other's neighbour. Empty: every clip is its own take.
  std::vector<int32_t> takes;

  /// True when an example clip is given (as style vectors, joints or both).
  bool has_example() const { return example.has_value() || example_motion.frame_count > 0; }
  /// The example anchor matched with dance frame `dance_frame`: the first anchor + dance_frame,
  /// clamped to the example's valid anchors (of its style vectors when present, else of its
  /// joints); −1 without an example.
  int example_frame(int64_t dance_frame) const;
};

/// Builds a guide from the parts of an analysis: library clips (kept by reference), frozen
/// statistics, posture distance range and an optional example (copied, scored with `stats`).
/// Fails when the statistics are empty (analysis without the style stage), the distance range is
/// empty, or the example is not a 30 fps clip with at least one 35-frame window.
Result<StyleGuide> make_style_guide(std::span<const CanonicalMotion> clips,
                                    const ZScoreStats& stats, double distance_min,
                                    double distance_max, const CanonicalMotion* example = nullptr,
                                    const StyleLibraryOptions& options = {});

/// The style weights a graph ranks by (used_style_weights: SPACE dropped for lmamg27); equal when
/// all of them are 0 (an mg graph may carry zero weights), so S is always defined.
StyleWeights guide_weights(const GraphParams& params);

/// S (LMA_SPEC §8, weighted with `weights`) between window `frame_a` of `a` and window `frame_b`
/// of `b`, with the guide's correlation options. Fails for frames without a window.
Result<double> guide_style_similarity(const StyleGuide& guide, const StyleWeights& weights,
                                      const StyleVectors& a, int frame_a, const StyleVectors& b,
                                      int frame_b);

/// How similar the example's window at anchor `example_frame` is to library window (clip,
/// frame), by the graph's criterion (C-44): S with the graph's weights for the LMA methods,
/// P = 1 − (D − D_min)/(D_max − D_min) for mg (not clamped: an example window may lie outside the
/// library's range). Fails without an example (or, for mg, without library motions).
Result<double> example_similarity(const StyleGuide& guide, const GraphParams& params,
                                  int example_frame, int32_t clip, int32_t frame);

}  // namespace ks
