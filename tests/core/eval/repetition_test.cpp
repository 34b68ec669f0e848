// Tests of core/eval/repetition: the repetition figures of small compositions, each worked out by
// hand in the comment beside it.

#include "core/eval/repetition.h"

#include <doctest/doctest.h>

#include "core/eval/metrics.h"

using namespace ks;

namespace {

// A composition of these segments (the transitions are not read).
Composition of(std::vector<CompositionSegment> segments) {
  Composition c;
  c.segments = std::move(segments);
  c.transitions.resize(c.segments.empty() ? 0 : c.segments.size() - 1);
  return c;
}

}  // namespace

TEST_CASE("repetition: a 34-frame phrase played three times") {
  // Clip 0 frames 100 … 133 three times over: dance frames 0 … 101. The first 34 are new; each
  // of the 68 after them replays the frame played 34 dance frames before (≤ 1800): 68 / 102 = 2/3
  // repeated, in one run of 68 frames = 68 / 30 = 2.2667 s. Two segments after the first, both
  // 34 frames long (not short): 0.
  const RepetitionScore s = score_repetition(of({{0, 100, 133}, {0, 100, 133}, {0, 100, 133}}));
  CHECK(s.frames == 102);
  CHECK(s.repeated_frames == 68);
  CHECK(s.repeat_share() == doctest::Approx(2.0 / 3.0));
  CHECK(s.longest_repeat == 68);
  CHECK(s.longest_repeat_s() == doctest::Approx(68.0 / 30.0));
  CHECK(s.later_segments == 2);
  CHECK(s.short_segments == 0);
  CHECK(s.short_segment_share() == 0.0);
}

TEST_CASE("repetition: a replay counts within 1800 dance frames, not 1801") {
  static_assert(kRepeatWindowFrames == 1800);
  // Clip 0 frames 0 … 9 at dance frames 0 … 9, then clip 1 frames 0 … 1789 (dance frames
  // 10 … 1799), then clip 0 frames 0 … 9 again at 1800 … 1809: each is 1800 frames after its
  // first playing, so all 10 repeat (10 / 1810), one run of 10 frames (1/3 s). The last segment
  // is 10 frames long: 1 short of 2 later segments.
  RepetitionScore s = score_repetition(of({{0, 0, 9}, {1, 0, 1789}, {0, 0, 9}}));
  CHECK(s.frames == 1810);
  CHECK(s.repeated_frames == 10);
  CHECK(s.repeat_share() == doctest::Approx(10.0 / 1810.0));
  CHECK(s.longest_repeat_s() == doctest::Approx(10.0 / 30.0));
  CHECK(s.short_segment_share() == doctest::Approx(0.5));
  // One frame more in between: 1801 frames apart, no repeat.
  s = score_repetition(of({{0, 0, 9}, {1, 0, 1790}, {0, 0, 9}}));
  CHECK(s.repeated_frames == 0);
  CHECK(s.longest_repeat == 0);
  CHECK(s.repeat_share() == 0.0);
}

TEST_CASE("repetition: runs of repeats, overlapping replays and short segments") {
  static_assert(kShortSegmentFrames == 30);
  // Clip 2 frames 50 … 99 (dance 0 … 49), clip 3 frames 0 … 28 (29 frames, short), clip 2
  // frames 80 … 119 (40 frames: 80 … 99 replay, 100 … 119 are new), clip 3 frames 20 … 49
  // (30 frames, not short: 20 … 28 replay, 29 … 49 new). Repeats 20 + 9 = 29 of
  // 50 + 29 + 40 + 30 = 149 frames; the longest run is the 20 frames 80 … 99 (2/3 s); short
  // segments: 1 (the 29-frame one) of 3 after the first.
  const RepetitionScore s =
      score_repetition(of({{2, 50, 99}, {3, 0, 28}, {2, 80, 119}, {3, 20, 49}}));
  CHECK(s.frames == 149);
  CHECK(s.repeated_frames == 29);
  CHECK(s.longest_repeat == 20);
  CHECK(s.longest_repeat_s() == doctest::Approx(20.0 / 30.0));
  CHECK(s.later_segments == 3);
  CHECK(s.short_segments == 1);
  CHECK(s.short_segment_share() == doctest::Approx(1.0 / 3.0));
  // A dance of one segment, however short, and an empty one: no later segment, no repeat.
  const RepetitionScore one = score_repetition(of({{0, 10, 14}}));
  CHECK(one.short_segment_share() == 0.0);
  CHECK(one.repeat_share() == 0.0);
  CHECK(score_repetition(Composition{}).frames == 0);
  CHECK(score_repetition(Composition{}).repeat_share() == 0.0);
}

TEST_CASE("repetition figures: means over runs") {
  // Runs: the phrase three times (2/3, 68/30 s, 0 short) and the 10-frame replay (10/1810,
  // 1/3 s, 1/2 short).
  const std::vector<RepetitionScore> rep = {
      score_repetition(of({{0, 100, 133}, {0, 100, 133}, {0, 100, 133}})),
      score_repetition(of({{0, 0, 9}, {1, 0, 1789}, {0, 0, 9}}))};
  const std::vector<TransitionScore> runs(2);
  const RunSummary s = summarize_runs(runs, rep);
  CHECK(s.repeat_share == doctest::Approx((2.0 / 3.0 + 10.0 / 1810.0) / 2.0));
  CHECK(s.longest_repeat_s == doctest::Approx((68.0 / 30.0 + 10.0 / 30.0) / 2.0));
  CHECK(s.short_segment_share == doctest::Approx(0.25));
  const RunSummary none = summarize_runs(runs);
  CHECK(none.repeat_share == 0.0);
  CHECK(none.longest_repeat_s == 0.0);
}
