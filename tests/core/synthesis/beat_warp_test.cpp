// Beat-synchronous warping: the time map through hand-made pairs (a kinematic beat moved exactly
// onto a music beat; one beyond the bound left alone), the ±w slope bound checked by finite
// differences over the whole map, its inverse, the warped clip's continuity, and bad input.

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "core/synthesis/beat_warp.h"

using namespace ks;

namespace {

// The smallest and largest slope of the map by central differences on a fine grid.
std::pair<double, double> sampled_slopes(const TimeWarp& w, double from, double to) {
  const double h = 1e-4;
  double lo = 1e9, hi = -1e9;
  for (double u = from + h; u < to - h; u += 0.001) {
    const double s = (w.at(u + h) - w.at(u - h)) / (2 * h);
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  return {lo, hi};
}

// A clip of one joint moving 1 cm along x per frame at 30 fps.
Clip walking_clip(int frames) {
  Clip c;
  c.skeleton.joints.resize(1);
  c.skeleton.joints[0].parent = -1;
  c.fps = 30.0;
  c.frame_count = frames;
  for (int f = 0; f < frames; ++f) {
    c.translations.push_back(Vec3(0.01 * f, 0.0, 0.0));
    c.rotations.push_back(Quat::Identity());
  }
  return c;
}

}  // namespace

TEST_CASE("a kinematic beat 40 ms off a music beat is moved exactly onto it") {
  const std::vector<TimePair> fixed = {{0.0, 0.0}, {2.0, 2.0}};
  const std::vector<double> kinematic = {1.0}, music = {1.04};
  std::vector<TimePair> matched;
  Result<TimeWarp> w = beat_warp(fixed, kinematic, music, 0.15, &matched);
  REQUIRE(w.ok());
  // Secants 1.04 and 0.96; the ends keep tangent 1 and the new knot may take [0.97, 1.03]
  // (3 * 1.04 - 1 - m and 3 * 0.96 - 1 - m within 1 ± 0.15): it takes their mean, 1.
  REQUIRE(matched.size() == 1);
  CHECK(w->at(1.0) == doctest::Approx(1.04).epsilon(1e-12));
  CHECK(w->at(0.0) == doctest::Approx(0.0));
  CHECK(w->at(2.0) == doctest::Approx(2.0));
  CHECK(w->slope[1] == doctest::Approx(1.0));
  const auto [lo, hi] = w->slope_range();
  CHECK(lo >= 0.85 - 1e-12);
  CHECK(hi <= 1.15 + 1e-12);
}

TEST_CASE("a music beat the bound cannot reach leaves the kinematic beat where it is") {
  const std::vector<TimePair> fixed = {{0.0, 0.0}, {2.0, 2.0}};
  const std::vector<double> kinematic = {1.0}, music = {1.2};
  std::vector<TimePair> matched;
  Result<TimeWarp> w = beat_warp(fixed, kinematic, music, 0.15, &matched);
  REQUIRE(w.ok());
  CHECK(matched.empty());  // secants 1.2 and 0.8 are beyond 1 ± 0.15 themselves
  CHECK(w->at(1.0) == doctest::Approx(1.0));
  // Without warping nothing moves.
  Result<TimeWarp> off = beat_warp(fixed, kinematic, std::vector<double>{1.05}, 0.0, &matched);
  REQUIRE(off.ok());
  CHECK(matched.empty());
  CHECK(off->at(1.0) == doctest::Approx(1.0));
}

TEST_CASE("the warp's slope stays within 1 ± w everywhere, checked by finite differences") {
  // Cuts on a 140 BPM grid at mean slopes within ±w/3 (as the composer places them), kinematic
  // beats every 0.37 s and music beats every 60/140 s.
  for (const double warp : {0.05, 0.15, 0.3}) {
    const double period = 60.0 / 140.0;
    std::vector<double> music;
    for (int k = 0; k < 200; ++k) music.push_back(k * period);
    std::vector<TimePair> fixed = {{0.0, 0.0}};
    double u = 0.0, t = 0.0;
    const double slopes[] = {1.0 + warp / 3, 1.0 - warp / 3, 1.0, 1.0 + warp / 4, 1.0 - warp / 3};
    for (int k = 0; k < 20; ++k) {
      const double length = 1.0 + 0.37 * (k % 4);
      u += length;
      t += length * slopes[k % 5];
      fixed.push_back({u, t});
    }
    std::vector<double> kinematic;
    for (double k = 0.2; k < u; k += 0.37) kinematic.push_back(k);
    std::vector<TimePair> matched;
    Result<TimeWarp> w = beat_warp(fixed, kinematic, music, warp, &matched);
    REQUIRE(w.ok());
    INFO("warp " << warp);
    if (warp >= 0.15) CHECK_FALSE(matched.empty());  // at 0.05 none may be in reach
    const auto [lo, hi] = sampled_slopes(*w, 0.0, u);
    CHECK(lo >= 1.0 - warp - 1e-6);
    CHECK(hi <= 1.0 + warp + 1e-6);
    for (const TimePair& p : fixed) CHECK(w->at(p.source) == doctest::Approx(p.played));
    for (const TimePair& p : matched) CHECK(w->at(p.source) == doctest::Approx(p.played));
    for (double x = 0.1; x < u; x += 0.7) {
      CHECK(w->source_at(w->at(x)) == doctest::Approx(x).epsilon(1e-9));
    }
  }
}

TEST_CASE("a warped clip moves continuously, its speed within the bound's inverse") {
  const Clip clip = walking_clip(120);
  const std::vector<TimePair> fixed = {{0.0, 0.0}, {2.0, 2.1}, {4.0, 4.1}};
  Result<TimeWarp> w = beat_warp(fixed, std::vector<double>{}, std::vector<double>{}, 0.15);
  REQUIRE(w.ok());
  const Clip played = warp_clip(clip, *w);
  CHECK(played.frame_count == 123);  // 4.1 s at 30 fps
  for (int n = 1; n < played.frame_count; ++n) {
    const double step = played.translation(n, 0).x() - played.translation(n - 1, 0).x();
    CHECK(step >= 0.01 / 1.15 - 1e-9);
    CHECK(step <= 0.01 / 0.85 + 1e-9);
  }
  CHECK(played.translation(0, 0).x() == doctest::Approx(0.0));
  CHECK(played.translation(played.frame_count - 1, 0).x() == doctest::Approx(1.19).epsilon(0.01));
}

TEST_CASE("beat warping refuses bad warps, too few or unordered times, and a fixed overshoot") {
  const std::vector<TimePair> two = {{0.0, 0.0}, {1.0, 1.0}};
  const std::vector<double> none;
  CHECK_FALSE(beat_warp(two, none, none, 0.6).ok());
  CHECK_FALSE(beat_warp(two, none, none, -0.1).ok());
  CHECK_FALSE(beat_warp(std::vector<TimePair>{{0.0, 0.0}}, none, none, 0.1).ok());
  CHECK_FALSE(beat_warp(std::vector<TimePair>{{0.0, 0.0}, {1.0, -1.0}}, none, none, 0.1).ok());
  CHECK_FALSE(beat_warp(std::vector<TimePair>{{0.0, 0.0}, {NAN, 1.0}}, none, none, 0.1).ok());
  const Result<TimeWarp> over =
      beat_warp(std::vector<TimePair>{{0.0, 0.0}, {1.0, 1.3}}, none, none, 0.15);
  REQUIRE_FALSE(over.ok());
  CHECK(over.error().message.find("slope") != std::string::npos);
  CHECK_FALSE(beat_warp(two, none, std::vector<double>{1.0, 0.5}, 0.1).ok());
}
