// A recorded piece: Kenta Cho's "gr1" from Debian's gunroar-data (BSD licence), 55 s of
// electronic music at 140 BPM (the autocorrelation of its onset strength peaks at 69.8 and
// 139.7 BPM, the lag resolution of that check). Skipped when the package is absent.

#include <doctest/doctest.h>

#include <cmath>

#include "core/audio/beat_tracking.h"
#include "tests/test_support.h"

using namespace ks;

TEST_CASE("recorded music: decoded whole, tempo 140 BPM, steady beats through the track") {
  KS_REQUIRE_MUSIC();
  Result<AudioTrack> track = read_audio_file(test::music_track());
  REQUIRE(track.ok());
  CHECK(track->sample_rate == 44100);
  CHECK(track->channels == 1);
  CHECK(track->samples.size() == 2419198);  // 54.86 s
  Result<BeatTrack> r = track_beats(*track);
  REQUIRE(r.ok());
  CHECK(std::abs(r->bpm - 140.0) <= 0.5);
  // Nine in ten intervals are within 5 % of a 140 BPM beat (the tracker settles in its first
  // seconds), and the beats reach from the first second to the last.
  const double period = 60.0 / 140.0;
  int steady = 0;
  for (size_t i = 1; i < r->beats.size(); ++i) {
    if (std::abs(r->beats[i] - r->beats[i - 1] - period) <= 0.05 * period) ++steady;
  }
  CHECK(steady >= 0.9 * static_cast<double>(r->beats.size() - 1));
  CHECK(r->beats.front() < 1.0);
  CHECK(r->beats.back() > track->seconds() - 1.0);
  CHECK(r->periodicity >= 0.15);
}
