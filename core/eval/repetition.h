#pragma once
// How much a dance repeats itself, computed on its segments (label-free): the share of dance
// frames that replay a clip frame the dance played less than a minute before, the longest run of
// such frames, and the share of segments too short to read as a phrase.

#include <cstdint>

#include "core/synthesis/composition.h"

namespace ks {

/// A replayed (clip, frame) counts as a repeat when the dance played it at most this many dance
/// frames before (60 s at 30 fps).
inline constexpr int64_t kRepeatWindowFrames = 1800;

/// Segments shorter than this many frames count as short (1 s at 30 fps).
inline constexpr int32_t kShortSegmentFrames = 30;

/// The repetition figures of one dance.
struct RepetitionScore {
  /// Frames the dance plays.
  int64_t frames = 0;
  /// Dance frames that replay a (clip, frame) already played in the previous kRepeatWindowFrames
  /// frames of the dance.
  int64_t repeated_frames = 0;
  /// Longest run of consecutive repeated dance frames.
  int64_t longest_repeat = 0;
  /// Segments after the first.
  int64_t later_segments = 0;
  /// Segments after the first that are shorter than kShortSegmentFrames.
  int64_t short_segments = 0;

  /// repeated_frames / frames (0 for an empty dance).
  double repeat_share() const {
    return frames > 0 ? static_cast<double>(repeated_frames) / static_cast<double>(frames) : 0.0;
  }
  /// longest_repeat in seconds at 30 fps.
  double longest_repeat_s() const { return static_cast<double>(longest_repeat) / 30.0; }
  /// short_segments / later_segments (0 when the dance has at most one segment).
  double short_segment_share() const {
    return later_segments > 0
               ? static_cast<double>(short_segments) / static_cast<double>(later_segments)
               : 0.0;
  }
};

/// Scores a composition's repetition (its segments must have first ≤ last and clips ≥ 0).
RepetitionScore score_repetition(const Composition& composition);

}  // namespace ks
