// Tests of compose_for_duration and truncate_composition (core/workflow/dance_duration.h): the
// durations refused, dances of a number of transitions and of a number of seconds on a small
// hand-made graph, and a dance cut by hand.

#include "core/workflow/dance_duration.h"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "tests/core/synthesis/policy_fixtures.h"

using namespace ks;

namespace {

// Three clips of 400 frames, every clip joined to every other (see PairLibrary).
const test::PairLibrary& library() {
  static const test::PairLibrary lib(
      3, [](int, int) { return true; }, [](int, int) { return 0.95f; }, GraphMethod::mg);
  return lib;
}

Result<ComposedDance> compose_with(int transitions, std::optional<double> seconds) {
  DanceDurationOptions o;
  o.transitions = transitions;
  o.seconds = seconds;
  return compose_for_duration(library().graph, library().table, o);
}

}  // namespace

TEST_CASE("compose_for_duration refuses durations out of range") {
  CHECK_FALSE(compose_with(-1, std::nullopt).ok());
  CHECK_FALSE(compose_with(kMaxDanceTransitions + 1, std::nullopt).ok());
  CHECK_FALSE(compose_with(10, 0.0).ok());  // zero seconds
  CHECK_FALSE(compose_with(10, -2.0).ok());
  CHECK_FALSE(compose_with(10, kMaxDanceSeconds + 1.0).ok());
  CHECK_FALSE(compose_with(10, std::numeric_limits<double>::quiet_NaN()).ok());
  Result<ComposedDance> zero = compose_with(10, 0.0);
  REQUIRE_FALSE(zero.ok());
  CHECK(zero.error().message.find("seconds must be positive") != std::string::npos);
  // The policy's own errors come through.
  DanceDurationOptions bad;
  bad.policy.min_interval = 0;
  CHECK_FALSE(compose_for_duration(library().graph, library().table, bad).ok());
}

TEST_CASE("compose_for_duration: a number of transitions") {
  for (int n : {0, 1, 5}) {
    Result<ComposedDance> d = compose_with(n, std::nullopt);
    REQUIRE_MESSAGE(d.ok(), (d.ok() ? "" : d.error().message));
    CHECK(d->composition.transitions.size() == static_cast<size_t>(n));
    CHECK(d->composition.segments.size() == static_cast<size_t>(n) + 1);
    CHECK(d->stats.transitions == n);
    CHECK(validate_composition(d->composition, library().frames).ok());
  }
}

TEST_CASE("compose_for_duration: a number of seconds at 30 fps") {
  // 10 s = 300 frames; 2.5 s = 75 frames; 0.01 s rounds to 0 frames and is kept at 1.
  for (auto [seconds, frames] : {std::pair{10.0, 300}, std::pair{2.5, 75}, std::pair{0.01, 1}}) {
    Result<ComposedDance> d = compose_with(10, seconds);
    REQUIRE_MESSAGE(d.ok(), (d.ok() ? "" : d.error().message));
    CHECK(d->composition.frame_count() == frames);
    CHECK(validate_composition(d->composition, library().frames).ok());
    for (const CompositionSegment& s : d->composition.segments) {
      if (d->composition.segments.size() > 1) CHECK(s.length() >= 30);  // 1 s, the default
    }
  }
  // One frame is one segment without a cut.
  Result<ComposedDance> one = compose_with(10, 0.01);
  REQUIRE(one.ok());
  CHECK(one->composition.segments.size() == 1);
  CHECK(one->composition.transitions.empty());
  // A dance far longer than the first guess (600 s = 18,000 frames) is composed long enough.
  Result<ComposedDance> long_dance = compose_with(10, 600.0);
  REQUIRE(long_dance.ok());
  CHECK(long_dance->composition.frame_count() == 18000);
}

TEST_CASE("truncate_composition keeps the first frames of a dance") {
  Composition c;
  c.segments = {{0, 10, 19}, {1, 30, 49}, {2, 0, 9}};  // 10 + 20 + 10 frames
  c.transitions.resize(2);
  Composition cut = c;
  truncate_composition(cut, 15);  // 10 frames of segment 0 and 5 of segment 1: frames 30 … 34
  REQUIRE(cut.segments.size() == 2);
  CHECK(cut.segments[1].first == 30);
  CHECK(cut.segments[1].last == 34);
  CHECK(cut.transitions.size() == 1);
  cut = c;
  truncate_composition(cut, 10);  // exactly the first segment
  CHECK(cut.segments.size() == 1);
  CHECK(cut.segments[0].last == 19);
  CHECK(cut.transitions.empty());
  cut = c;
  truncate_composition(cut, 100);  // longer than the dance: unchanged
  CHECK(cut.segments.size() == 3);
  CHECK(cut.segments[2].last == 9);
}

TEST_CASE("a cut to a number of frames never leaves a last segment shorter than min_segment") {
  // Segments of 50, 50 and 100 frames cut to 110 frames leave 10 of the third: too short for
  // 30, so the second plays on through its clip instead, frames 30 … 89 (50 + 60 = 110).
  Composition c;
  c.segments = {{0, 10, 59}, {1, 30, 79}, {2, 0, 99}};
  c.transitions.resize(2);
  const std::vector<int32_t> frames = {100, 100, 100};
  Composition cut = c;
  truncate_composition(cut, 110);
  end_without_sliver(cut, 30, frames);
  REQUIRE(cut.segments.size() == 2);
  CHECK(cut.transitions.size() == 1);
  CHECK(cut.segments[1] == CompositionSegment{1, 30, 89});
  CHECK(cut.frame_count() == 110);
  // When its clip ends first (85 frames: last frame 84) the dance ends 5 frames early.
  cut = c;
  truncate_composition(cut, 110);
  end_without_sliver(cut, 30, std::vector<int32_t>{100, 85, 100});
  CHECK(cut.segments[1] == CompositionSegment{1, 30, 84});
  CHECK(cut.frame_count() == 105);
  // 10 frames are enough for a minimum of 10; a single segment stays however short.
  cut = c;
  truncate_composition(cut, 110);
  end_without_sliver(cut, 10, frames);
  CHECK(cut.segments.size() == 3);
  cut = c;
  truncate_composition(cut, 20);
  end_without_sliver(cut, 30, frames);
  REQUIRE(cut.segments.size() == 1);
  CHECK(cut.segments[0] == CompositionSegment{0, 10, 29});
}
