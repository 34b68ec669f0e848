// The Beat Align Score and the cuts on beats, on beat lists whose values are worked out by hand,
// and against a brute-force reference.

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "core/eval/beat_alignment.h"

using namespace ks;

TEST_CASE("beat align score: invalid sigma, times and orders are refused") {
  const double k[] = {1.0};
  const double m[] = {1.0, 2.0};
  CHECK_FALSE(beat_align_score(k, m, 0.0).ok());
  CHECK_FALSE(beat_align_score(k, m, -0.05).ok());
  CHECK_FALSE(beat_align_score(k, m, std::numeric_limits<double>::infinity()).ok());
  const double backwards[] = {2.0, 1.0};
  CHECK(beat_align_score(k, backwards).error().message ==
        "music beat times must be in increasing order");
  const double nan[] = {std::nan("")};
  CHECK_FALSE(beat_align_score(nan, m).ok());
  CHECK_FALSE(beat_align_score(k, nan).ok());
}

TEST_CASE("beat align score: hand-made beat lists") {
  const double music[] = {0.0, 1.0, 2.0};
  // On a beat: exp(0) = 1.
  const double on[] = {1.0};
  CHECK(*beat_align_score(on, music) == doctest::Approx(1.0));
  // 0.05 s off (one σ): exp(−1/2); the mean with an exact beat is (1 + e^−½) / 2 = 0.80327.
  const double one_sigma[] = {1.0, 2.05};
  CHECK(*beat_align_score(one_sigma, music) == doctest::Approx((1.0 + std::exp(-0.5)) / 2.0));
  CHECK(*beat_align_score(one_sigma, music) == doctest::Approx(0.8032653299));
  // 0.1 s from the nearest beat (0.9 is nearer 1.0 than 0.0): exp(−0.01 / 0.005) = e^−2.
  const double near[] = {0.9};
  CHECK(*beat_align_score(near, music) == doctest::Approx(std::exp(-2.0)));
  // Before the first beat and after the last: the nearest is the first or the last.
  const double outside[] = {-0.05, 2.1};
  CHECK(*beat_align_score(outside, music) ==
        doctest::Approx((std::exp(-0.5) + std::exp(-2.0)) / 2.0));
  // A σ of 0.1 s makes 0.1 s one σ.
  CHECK(*beat_align_score(near, music, 0.1) == doctest::Approx(std::exp(-0.5)));
  // Halfway between beats 0.5 s apart: exp(−0.0625 / 0.005) = e^−12.5.
  const double half[] = {0.5};
  CHECK(*beat_align_score(half, music) == doctest::Approx(std::exp(-12.5)));
}

TEST_CASE("beat align score: no kinematic or no music beats score 0") {
  const double music[] = {0.0, 1.0};
  CHECK(*beat_align_score({}, music) == 0.0);
  const double k[] = {0.0};
  CHECK(*beat_align_score(k, {}) == 0.0);
}

TEST_CASE("beat align score: equal to a brute-force reference on random lists") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> time(0.0, 30.0);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> kinematic(1 + trial * 7), music(2 + trial * 5);
    for (double& t : kinematic) t = time(rng);
    for (double& t : music) t = time(rng);
    std::sort(music.begin(), music.end());
    double sum = 0.0;
    for (const double tk : kinematic) {
      double best = std::numeric_limits<double>::infinity();
      for (const double tm : music) best = std::min(best, (tk - tm) * (tk - tm));
      sum += std::exp(-best / (2.0 * 0.05 * 0.05));
    }
    CHECK(*beat_align_score(kinematic, music) == doctest::Approx(sum / kinematic.size()));
  }
}

TEST_CASE("cuts on beats: the share within the tolerance, inclusive") {
  const double music[] = {1.0, 2.0};
  // At 30 fps one frame is 1/30 s: 1.0 and 1.02 are on a beat, 1.04 and 3.0 are not.
  const double cuts[] = {1.0, 1.02, 1.04, 3.0};
  CHECK(*cuts_on_beat_share(cuts, music, 1.0 / 30.0) == doctest::Approx(0.5));
  const double edge[] = {1.25};
  CHECK(*cuts_on_beat_share(edge, music, 0.25) == 1.0);
  CHECK(*cuts_on_beat_share({}, music, 0.1) == 0.0);
  CHECK_FALSE(cuts_on_beat_share(cuts, music, -0.1).ok());
}

TEST_CASE("cut times: the first frame after each cut, in seconds") {
  Composition c;
  c.segments = {{0, 0, 29}, {1, 10, 24}, {0, 40, 99}};  // 30, 15 and 60 frames
  c.transitions.resize(2);
  const std::vector<double> t = cut_times(c, 30.0);
  REQUIRE(t.size() == 2);
  CHECK(t[0] == doctest::Approx(1.0));
  CHECK(t[1] == doctest::Approx(1.5));
  CHECK(cut_times(Composition{}, 30.0).empty());
}

TEST_CASE("beat alignment of a motion: its kinematic beats scored, with sigma and frame rate") {
  // One joint stopping at 0.5, 1.5, 2.5 and 3.5 s (speed 1 + cos 2πt), scored against music
  // beats at 0.5 + k and then against beats a quarter second later.
  std::vector<Vec3> p;
  for (int f = 0; f <= 120; ++f) {
    const double t = f / 30.0;
    p.push_back(Vec3(t + std::sin(2.0 * std::numbers::pi * t) / (2.0 * std::numbers::pi), 0, 0));
  }
  const double on[] = {0.5, 1.5, 2.5, 3.5};
  Result<BeatAlignment> a = beat_alignment(p, 1, 30.0, on);
  REQUIRE(a.ok());
  CHECK(a->bas == doctest::Approx(1.0));
  CHECK(a->kinematic_beats == 4);
  CHECK(a->music_beats == 4);
  CHECK(a->sigma == 0.05);
  CHECK(a->fps == 30.0);
  const double late[] = {0.75, 1.75, 2.75, 3.75};
  CHECK(beat_alignment(p, 1, 30.0, late)->bas == doctest::Approx(std::exp(-12.5)));
}
