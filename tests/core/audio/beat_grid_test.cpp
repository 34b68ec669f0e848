// Beat grids, bars, fixed tempi and tapped tempi, on beat lists worked out by hand.

#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "core/audio/beat_grid.h"
#include "tests/test_support.h"

using namespace ks;

namespace {

const std::vector<double> kBeats = {0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5};

void check_times(const std::vector<double>& found, const std::vector<double>& expected) {
  REQUIRE(found.size() == expected.size());
  for (size_t i = 0; i < found.size(); ++i) CHECK(found[i] == doctest::Approx(expected[i]));
}

}  // namespace

TEST_CASE("beat grid: invalid beats, meters and downbeats are refused") {
  CHECK_FALSE(beat_grid({1.0}, 4, 0.0).ok());
  CHECK_FALSE(beat_grid({1.0, 1.0, 2.0}, 4, 0.0).ok());
  CHECK_FALSE(beat_grid({1.0, std::nan(""), 2.0}, 4, 0.0).ok());
  CHECK_FALSE(beat_grid(kBeats, 0, 0.0).ok());
  CHECK_FALSE(beat_grid(kBeats, 17, 0.0).ok());
  CHECK_FALSE(beat_grid(kBeats, 4, std::numeric_limits<double>::infinity()).ok());
  Result<BeatGrid> meter = beat_grid(kBeats, 0, 0.0);
  CHECK(meter.error().message == "beats per bar must be in [1, 16], not 0");
}

TEST_CASE("beat grid: the beat nearest the downbeat starts a bar, bars both ways from it") {
  // 1.4 s is nearest the third beat (1.5 s): bars at beats 2 and 6, the first two a pickup.
  Result<BeatGrid> g = beat_grid(kBeats, 4, 1.4);
  REQUIRE(g.ok());
  CHECK(g->bpm == doctest::Approx(120.0));
  CHECK(g->first_downbeat == 2);
  check_times(g->bars, {1.5, 3.5});
  CHECK_FALSE(g->fixed);
  // 1.25 s is as near 1.0 as 1.5: the earlier beat wins. In 3/4 from the first beat: 0.5, 2, 3.5.
  check_times(beat_grid(kBeats, 4, 1.25)->bars, {1.0, 3.0});
  check_times(beat_grid(kBeats, 3, 0.0)->bars, {0.5, 2.0, 3.5});
  // A downbeat late in the track still sets the bars of the beats before it: 3.5 is beat 6.
  CHECK(beat_grid(kBeats, 4, 9.0)->first_downbeat == 2);
}

TEST_CASE("fixed grid: beats at the phase plus whole periods inside the track") {
  // 120 BPM, phase 1.1 s, 5 s: beats 0.1, 0.6, ..., 4.6; the phase is beat 2, so bars 1.1, 3.1.
  Result<BeatGrid> g = fixed_grid(120.0, 1.1, 5.0, 4);
  REQUIRE(g.ok());
  CHECK(g->fixed);
  CHECK(g->bpm == 120.0);
  REQUIRE(g->beats.size() == 10);
  for (size_t i = 0; i < 10; ++i) CHECK(g->beats[i] == doctest::Approx(0.1 + 0.5 * i));
  CHECK(g->first_downbeat == 2);
  check_times(g->bars, {1.1, 3.1});
  // A phase two bars earlier (−0.9 s) gives the same grid; a phase of 0 starts a bar at 0.
  check_times(fixed_grid(120.0, -0.9, 5.0, 4)->bars, {1.1, 3.1});
  Result<BeatGrid> zero = fixed_grid(90.0, 0.0, 4.0, 3);
  REQUIRE(zero.ok());
  check_times(zero->beats, {0.0, 2.0 / 3.0, 4.0 / 3.0, 2.0, 8.0 / 3.0, 10.0 / 3.0});
  check_times(zero->bars, {0.0, 2.0});
}

TEST_CASE("fixed grid: tempi, phases and lengths out of range are refused") {
  CHECK(fixed_grid(10.0, 0.0, 5.0, 4).error().message ==
        "a tempo of 10.00 BPM is outside [20, 400]");
  CHECK_FALSE(fixed_grid(401.0, 0.0, 5.0, 4).ok());
  CHECK_FALSE(fixed_grid(120.0, std::nan(""), 5.0, 4).ok());
  CHECK_FALSE(fixed_grid(120.0, 0.0, 0.0, 4).ok());
  CHECK_FALSE(fixed_grid(120.0, 0.0, 1e9, 4).ok());
  CHECK_FALSE(fixed_grid(120.0, 0.0, 5.0, 0).ok());
  CHECK(fixed_grid(120.0, 0.0, 0.4, 4).error().message == "the track is shorter than two beats");
}

TEST_CASE("fitted phase: the circular mean of the beats modulo the period") {
  const double on[] = {0.1, 0.6, 1.1};
  CHECK(fitted_phase(on, 120.0) == doctest::Approx(0.1));
  // 0.48 s is 0.04 of a turn early, 1.04 s 0.08 late: the mean is 0.02 of a turn, 0.01 s.
  const double wrap[] = {0.48, 1.04};
  CHECK(fitted_phase(wrap, 120.0) == doctest::Approx(0.01));
  CHECK(fitted_phase({}, 120.0) == 0.0);
  CHECK(fitted_phase(on, 0.0) == 0.0);
}

TEST_CASE("tapped tempo: the least-squares line through the taps") {
  // Taps 0, 0.52, 0.98, 1.5 against 0..3: mean index 1.5, mean time 0.75; the products of the
  // deviations sum to 1.125 + 0.115 + 0.115 + 1.125 = 2.48 over 5, a slope of 0.496 s a beat.
  const double taps[] = {0.0, 0.52, 0.98, 1.5};
  Result<TapTempo> t = tap_tempo(taps);
  REQUIRE(t.ok());
  CHECK(t->bpm == doctest::Approx(60.0 / 0.496));
  CHECK(t->phase == doctest::Approx(0.75 - 0.496 * 1.5));
  const double two[] = {1.0, 1.4};
  CHECK(tap_tempo(two)->bpm == doctest::Approx(150.0));
}

TEST_CASE("tapped tempo: too few, unordered or implausible taps are refused") {
  const double one[] = {1.0};
  CHECK(tap_tempo(one).error().message == "a tapped tempo needs at least two taps");
  const double back[] = {1.0, 0.5};
  CHECK_FALSE(tap_tempo(back).ok());
  const double slow[] = {0.0, 5.0};
  CHECK(tap_tempo(slow).error().message == "the tapped tempo of 12.00 BPM is outside [20, 400]");
  const double fast[] = {0.0, 0.1};
  CHECK_FALSE(tap_tempo(fast).ok());
}
