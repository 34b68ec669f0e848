#pragma once
// Where things go on the timeline strip: the mapping between dance frames and x positions, the
// span of each segment, and which cut the playhead or a click is at. Plain arithmetic, so it is
// tested without a window.

#include <cstdint>
#include <span>
#include <vector>

namespace ks::ui {

/// The strip's horizontal extent and the dance it shows: frame f occupies
/// [x_of(f), x_of(f + 1)).
struct TimelineScale {
  /// Left edge of the strip, window coordinates.
  float x = 0.0f;
  /// Width of the strip (≥ 0).
  float width = 0.0f;
  /// Frames of the dance (≥ 0).
  int64_t frame_count = 0;

  /// Left edge of dance frame `frame` (fractional frames allowed; not clamped).
  float x_of(double frame) const;
  /// The frame under window x, clamped to the dance (0 for an empty dance or strip).
  int64_t frame_at(float x) const;
};

/// A segment's place on the strip.
struct TimelineSpan {
  /// Left edge.
  float x_begin = 0.0f;
  /// Right edge (≥ x_begin).
  float x_end = 0.0f;
};

/// The span of each segment, from the dance frames where they start (segment_start_frames():
/// one per segment plus the total at the end).
std::vector<TimelineSpan> segment_spans(std::span<const int64_t> segment_starts,
                                        const TimelineScale& scale);

/// The cut whose dance frame is nearest to `frame` (cut k is where segment k + 1 starts), or −1
/// when the dance has no cut. Ties go to the earlier cut.
int nearest_cut(std::span<const int64_t> segment_starts, int64_t frame);

/// The cut whose marker is within `tolerance` pixels of window x (the nearest one), or −1.
int cut_at_x(std::span<const int64_t> segment_starts, const TimelineScale& scale, float x,
             float tolerance);

}  // namespace ks::ui
