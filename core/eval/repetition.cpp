#include "core/eval/repetition.h"

#include <algorithm>
#include <limits>
#include <vector>

namespace ks {

RepetitionScore score_repetition(const Composition& composition) {
  RepetitionScore s;
  // When each clip frame was last played in the dance (one row per clip, as long as the dance
  // reaches into it).
  constexpr int64_t kNever = std::numeric_limits<int64_t>::min() / 2;
  std::vector<std::vector<int64_t>> last_played;
  for (const CompositionSegment& seg : composition.segments) {
    const size_t clip = static_cast<size_t>(seg.clip);
    if (last_played.size() <= clip) last_played.resize(clip + 1);
    std::vector<int64_t>& row = last_played[clip];
    if (row.size() <= static_cast<size_t>(seg.last)) row.resize(seg.last + 1, kNever);
  }
  int64_t t = 0, run = 0;
  for (size_t k = 0; k < composition.segments.size(); ++k) {
    const CompositionSegment& seg = composition.segments[k];
    if (k > 0) {
      ++s.later_segments;
      if (seg.length() < kShortSegmentFrames) ++s.short_segments;
    }
    std::vector<int64_t>& row = last_played[static_cast<size_t>(seg.clip)];
    for (int32_t f = seg.first; f <= seg.last; ++f, ++t) {
      const bool repeat = t - row[f] <= kRepeatWindowFrames;
      row[f] = t;
      run = repeat ? run + 1 : 0;
      s.repeated_frames += repeat ? 1 : 0;
      s.longest_repeat = std::max(s.longest_repeat, run);
    }
  }
  s.frames = t;
  return s;
}

}  // namespace ks
