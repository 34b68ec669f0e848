// Tempo and beats of click tracks made here, with exact tempi and a tempo change, in every
// format; the tracks without a beat; and the two measures the tracker's result is built on.

#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "core/audio/beat_tracking.h"
#include "tests/core/audio/audio_fixtures.h"

using namespace ks;

namespace {

// The beats in [from, to).
std::vector<double> between(const std::vector<double>& beats, double from, double to) {
  std::vector<double> out;
  for (const double b : beats) {
    if (b >= from && b < to) out.push_back(b);
  }
  return out;
}

double bpm_of(const std::vector<double>& beats) {
  std::vector<double> intervals;
  for (size_t i = 1; i < beats.size(); ++i) intervals.push_back(beats[i] - beats[i - 1]);
  return 60.0 / steady_period(intervals);
}

// Tracking fails on one line naming the track, saying why and that a fixed grid still works.
void check_no_beats(const AudioTrack& track, const std::string& why) {
  Result<BeatTrack> r = track_beats(track);
  REQUIRE_FALSE(r.ok());
  const std::string& m = r.error().message;
  CAPTURE(m);
  CHECK(m.rfind(track.path + ": " + why, 0) == 0);
  CHECK(test::contains(m, "a fixed BPM grid still works"));
  CHECK(m.find('\n') == std::string::npos);
}

AudioTrack in_memory(const std::string& name, std::vector<float> samples) {
  AudioTrack t;
  t.path = name;
  t.sample_rate = test::kTestRate;
  t.channels = 1;
  t.samples = std::move(samples);
  return t;
}

}  // namespace

TEST_CASE("a 120 BPM click track in every format: BPM within 0.5, beats within 10 ms") {
  const std::vector<double> clicks = steady_beats(0.25, 120.0, 30.0);
  REQUIRE(clicks.size() == 60);
  for (const char* ext : {".wav", ".flac", ".ogg", ".mp3"}) {
    CAPTURE(ext);
    Result<AudioTrack> track =
        read_audio_file(test::write_clicks(std::string("clicks120") + ext, clicks, 30.0));
    REQUIRE(track.ok());
    Result<BeatTrack> r = track_beats(*track);
    REQUIRE(r.ok());
    CHECK(std::abs(r->bpm - 120.0) <= 0.5);
    CHECK(r->seconds == doctest::Approx(30.0));
    CHECK(r->periodicity > 0.8);
    // Every beat is on a click, the filled-in first ones too, and every click up to the last
    // second has its beat.
    CHECK(test::worst_distance(r->beats, clicks) <= 0.010);
    CHECK(test::worst_distance(between(clicks, 0.0, 29.0), r->beats) <= 0.010);
    CHECK(r->filled_in >= 1);
  }
}

TEST_CASE("without filling in, the first beat comes after the tracker's lock-in") {
  const std::vector<double> clicks = steady_beats(0.25, 120.0, 12.0);
  AudioTrack track = in_memory("clicks", click_track(clicks, 12.0, test::kTestRate));
  BeatTrackingOptions o;
  o.extend_to_start = false;
  Result<BeatTrack> r = track_beats(track, o);
  REQUIRE(r.ok());
  CHECK(r->filled_in == 0);
  CHECK(r->beats.front() > 1.0);
  CHECK(test::worst_distance(r->beats, clicks) <= 0.010);
}

TEST_CASE("a tempo change from 120 to 150 BPM: each section's tempo and beats") {
  // 120 BPM from 0.25 s to 20.25 s, then 150 BPM (0.4 s a beat) to 40 s.
  std::vector<double> clicks = steady_beats(0.25, 120.0, 20.0);
  for (const double t : steady_beats(20.25, 150.0, 40.0)) clicks.push_back(t);
  Result<AudioTrack> track = read_audio_file(test::write_clicks("change.flac", clicks, 40.0));
  REQUIRE(track.ok());
  Result<BeatTrack> r = track_beats(*track);
  REQUIRE(r.ok());
  // The tracker follows the new tempo within 7 s; outside that every beat is on a click.
  const std::vector<double> before = between(r->beats, 0.0, 20.3);
  const std::vector<double> after = between(r->beats, 27.0, 40.0);
  CHECK(std::abs(bpm_of(before) - 120.0) <= 0.5);
  CHECK(std::abs(bpm_of(after) - 150.0) <= 0.5);
  CHECK(test::worst_distance(before, clicks) <= 0.010);
  CHECK(test::worst_distance(after, clicks) <= 0.010);
  CHECK(test::worst_distance(between(clicks, 0.0, 20.3), r->beats) <= 0.010);
  CHECK(test::worst_distance(between(clicks, 27.0, 39.0), r->beats) <= 0.010);
}

TEST_CASE("noise, a held tone and random hits are too irregular for beats") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> amplitude(-0.3f, 0.3f);
  std::vector<float> noise(20 * test::kTestRate);
  for (float& v : noise) v = amplitude(rng);
  check_no_beats(in_memory("noise", noise), "too irregular to find beats");
  std::vector<float> held(20 * test::kTestRate);
  for (size_t i = 0; i < held.size(); ++i) held[i] = 0.5f * std::sin(0.0627f * i);
  check_no_beats(in_memory("tone", held), "too irregular to find beats");
  std::uniform_real_distribution<double> gap(0.1, 1.2);
  std::vector<double> hits;
  for (double t = 0.1; t < 20.0; t += gap(rng)) hits.push_back(t);
  check_no_beats(in_memory("hits", click_track(hits, 20.0, test::kTestRate)),
                 "too irregular to find beats");
}

TEST_CASE("silence and a click track at -70 dBFS are too quiet for beats") {
  check_no_beats(in_memory("silence", std::vector<float>(10 * test::kTestRate, 0.0f)),
                 "too quiet to find beats (every sample is zero)");
  ClickSound faint;
  faint.amplitude = std::pow(10.0, -70.0 / 20.0);
  const std::vector<double> clicks = steady_beats(0.25, 120.0, 10.0);
  check_no_beats(in_memory("faint", click_track(clicks, 10.0, test::kTestRate, faint)),
                 "too quiet to find beats (peak -70.");
}

TEST_CASE("a track without samples has no beats to track") {
  Result<BeatTrack> r = track_beats(in_memory("empty", {}));
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().message == "empty: no audio samples");
}

TEST_CASE("steady period: the mean of the intervals within 10 % of their median") {
  // Median 0.5; 0.46, 0.5 and 0.53 are within 0.05 of it, 0.25 and 1.0 are not.
  const double a[] = {0.46, 1.0, 0.5, 0.25, 0.53};
  CHECK(steady_period(a) == doctest::Approx(1.49 / 3.0));
  // An even count: median 0.5 between 0.4 and 0.6, neither within 10 %: the median itself.
  const double b[] = {0.6, 0.4};
  CHECK(steady_period(b) == doctest::Approx(0.5));
  CHECK(steady_period({}) == 0.0);
}

TEST_CASE("periodicity of an impulse train: 0.75 at its period, worked by hand") {
  // 16 frames at 4 a second, an impulse every 4th: minus the mean 0.25, the four impulses are
  // 0.75 and the rest -0.25, energy 4 * 0.5625 + 12 * 0.0625 = 3. At the 1 s lag, three
  // impulse pairs and nine quiet pairs give 1.6875 + 0.5625 = 2.25, so 2.25 / 3; the lags of
  // 0.5, 0.75 and 1.25 s pair impulses with quiet frames and come out negative.
  std::vector<double> x(16, 0.0);
  for (int i = 0; i < 16; i += 4) x[i] = 1.0;
  CHECK(periodicity(x, 4.0, 0.5, 1.5) == doctest::Approx(0.75));
  CHECK(periodicity(x, 4.0, 0.5, 0.75) == 0.0);
  CHECK(periodicity(std::vector<double>(16, 2.0), 4.0, 0.5, 1.5) == 0.0);
  CHECK(periodicity({}, 4.0, 0.5, 1.5) == 0.0);
}
