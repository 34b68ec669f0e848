// The grid a user asks for: tracked beats, a BPM override (its phase fitted to the tracked
// beats or given), and a fixed grid for a track without beats.

#include <doctest/doctest.h>

#include <random>

#include "core/audio/music_beats.h"
#include "tests/core/audio/audio_fixtures.h"

using namespace ks;

namespace {

// 20 s of clicks at 120 BPM from 0.25 s.
const std::vector<double>& clicks() {
  static const std::vector<double> c = steady_beats(0.25, 120.0, 20.0);
  return c;
}

AudioTrack clicks_track() {
  AudioTrack t;
  t.path = "clicks";
  t.sample_rate = test::kTestRate;
  t.channels = 1;
  t.samples = click_track(clicks(), 20.0, test::kTestRate);
  return t;
}

AudioTrack noise_track() {
  AudioTrack t = clicks_track();
  t.path = "noise";
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-0.3f, 0.3f);
  for (float& v : t.samples) v = u(rng);
  return t;
}

}  // namespace

TEST_CASE("no choices: the tracked beats, a bar from the first beat") {
  Result<MusicBeats> m = music_beats(clicks_track(), {});
  REQUIRE(m.ok());
  REQUIRE(m->tracked.has_value());
  CHECK_FALSE(m->grid.fixed);
  CHECK(m->grid.beats == m->tracked->beats);
  CHECK(m->grid.bpm == doctest::Approx(120.0).epsilon(0.004));
  CHECK(m->grid.first_downbeat == 0);
  CHECK(m->grid.bars.size() == (m->grid.beats.size() + 3) / 4);
  CHECK(m->tracking_problem.empty());
}

TEST_CASE("a downbeat moves the bars to the beat nearest it, in the chosen meter") {
  MusicBeatOptions o;
  o.downbeat = 1.3;  // nearest the click at 1.25 s, the third beat
  o.beats_per_bar = 3;
  Result<MusicBeats> m = music_beats(clicks_track(), o);
  REQUIRE(m.ok());
  CHECK(m->grid.first_downbeat == 2);
  CHECK(m->grid.beats_per_bar == 3);
  CHECK(std::abs(m->grid.bars[0] - 1.25) <= 0.010);
  CHECK(std::abs(m->grid.bars[1] - 2.75) <= 0.010);
}

TEST_CASE("a BPM override: a fixed grid, in phase with the tracked beats or at the downbeat") {
  MusicBeatOptions o;
  o.bpm = 120.0;
  Result<MusicBeats> m = music_beats(clicks_track(), o);
  REQUIRE(m.ok());
  CHECK(m->grid.fixed);
  CHECK(m->grid.bpm == 120.0);
  CHECK(m->tracked.has_value());
  CHECK(m->grid.beats.size() == 40);
  CHECK(test::worst_distance(m->grid.beats, clicks()) <= 0.010);
  o.downbeat = 0.1;
  m = music_beats(clicks_track(), o);
  REQUIRE(m.ok());
  CHECK(m->grid.beats.front() == doctest::Approx(0.1));
  CHECK(m->grid.bars[1] == doctest::Approx(2.1));
}

TEST_CASE("a track without beats: an error, or with a BPM a fixed grid from 0 and the reason") {
  Result<MusicBeats> none = music_beats(noise_track(), {});
  REQUIRE_FALSE(none.ok());
  CHECK(test::contains(none.error().message, "noise: too irregular to find beats"));
  MusicBeatOptions o;
  o.bpm = 100.0;
  Result<MusicBeats> m = music_beats(noise_track(), o);
  REQUIRE(m.ok());
  CHECK_FALSE(m->tracked.has_value());
  CHECK(test::contains(m->tracking_problem, "too irregular"));
  CHECK(m->grid.beats.front() == 0.0);
  CHECK(m->grid.beats[1] == doctest::Approx(0.6));
  CHECK(m->grid.beats.size() == 34);  // 0, 0.6, ..., 19.8
  o.bpm = 1000.0;
  Result<MusicBeats> bad = music_beats(noise_track(), o);
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.error().message == "noise: a tempo of 1000.00 BPM is outside [20, 400]");
}
