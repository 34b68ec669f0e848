// Kinematic beats: local minima of the smoothed mean joint speed, on motions whose speed
// minima are known by construction.

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "core/analysis/kinematic_beats.h"

using namespace ks;

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// A joint along x with x(t) = t + sign · sin(2π t) / 2π: speed 1 + sign · cos(2π t), so with
// sign +1 it stops at t = 0.5, 1.5, ... and with sign −1 at t = 0, 1, 2, ...
Vec3 pulsing(double t, double sign, double y) {
  return Vec3(t + sign * std::sin(kTwoPi * t) / kTwoPi, y, 0.0);
}

// 4 s at 30 fps of `joints` joints, joint j at height j, the first pulsing with sign +1 and the
// others with `other_sign`.
std::vector<Vec3> motion(int joints, double other_sign) {
  std::vector<Vec3> p;
  for (int f = 0; f <= 120; ++f) {
    for (int j = 0; j < joints; ++j) p.push_back(pulsing(f / 30.0, j == 0 ? 1.0 : other_sign, j));
  }
  return p;
}

}  // namespace

TEST_CASE("kinematic beats: invalid motions and options are refused") {
  const std::vector<Vec3> p = motion(2, 1.0);
  CHECK_FALSE(kinematic_beats(p, 0, 30.0).ok());
  CHECK_FALSE(kinematic_beats(p, 3, 30.0).ok());  // 242 positions are not frames of 3
  CHECK_FALSE(kinematic_beats(p, 2, 0.0).ok());
  CHECK_FALSE(kinematic_beats(p, 2, std::nan("")).ok());
  KinematicBeatOptions o;
  o.smoothing_seconds = -0.1;
  CHECK_FALSE(kinematic_beats(p, 2, 30.0, o).ok());
  o = {};
  o.window_seconds = 0.0;
  CHECK(kinematic_beats(p, 2, 30.0, o).error().message ==
        "kinematic beats: the window must be positive and finite");
  Result<KinematicBeats> short_motion = kinematic_beats({Vec3::Zero(), Vec3::Zero()}, 1, 30.0);
  REQUIRE(short_motion.ok());
  CHECK(short_motion->frames.empty());
}

TEST_CASE("kinematic beats: a joint that stops every second beats at each stop") {
  // Stops at 0.5, 1.5, 2.5 and 3.5 s: frames 15, 45, 75 and 105. Central differences and the
  // smoothing are symmetric about each stop, so the minimum stays on its frame.
  for (const double smoothing : {0.0, 0.05, 0.1}) {
    CAPTURE(smoothing);
    KinematicBeatOptions o;
    o.smoothing_seconds = smoothing;
    Result<KinematicBeats> b = kinematic_beats(motion(1, 1.0), 1, 30.0, o);
    REQUIRE(b.ok());
    CHECK(b->frames == std::vector<int32_t>{15, 45, 75, 105});
    REQUIRE(b->times.size() == 4);
    CHECK(b->times[2] == doctest::Approx(2.5));
    CHECK(b->speed.size() == 121);
  }
}

TEST_CASE("kinematic beats: the speed is the mean over joints") {
  // Two joints in step: the same stops. Two in antiphase: a steady mean speed of 1 m/s, and no
  // beat at all.
  Result<KinematicBeats> together = kinematic_beats(motion(2, 1.0), 2, 30.0);
  REQUIRE(together.ok());
  CHECK(together->frames == std::vector<int32_t>{15, 45, 75, 105});
  Result<KinematicBeats> antiphase = kinematic_beats(motion(2, -1.0), 2, 30.0);
  REQUIRE(antiphase.ok());
  CHECK(antiphase->frames.empty());
  // With three joints, two stopping at whole seconds, the whole seconds win: 30, 60, 90.
  Result<KinematicBeats> most = kinematic_beats(motion(3, -1.0), 3, 30.0);
  REQUIRE(most.ok());
  CHECK(most->frames == std::vector<int32_t>{30, 60, 90});
}

TEST_CASE("mean joint speed: central differences, one-sided at the ends") {
  // One joint at x = 0, 1, 4, 9 (frames at 10 fps): speeds 10, 20, 40, 50 m/s.
  const std::vector<Vec3> p = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(4, 0, 0), Vec3(9, 0, 0)};
  const std::vector<double> s = mean_joint_speed(p, 1, 10.0);
  REQUIRE(s.size() == 4);
  CHECK(s[0] == doctest::Approx(10.0));
  CHECK(s[1] == doctest::Approx(20.0));
  CHECK(s[2] == doctest::Approx(40.0));
  CHECK(s[3] == doctest::Approx(50.0));
}

TEST_CASE("local minima: lower than every value within the window, ends excluded") {
  const double v[] = {0.0, 3.0, 1.0, 2.0, 1.5, 4.0, 4.0, 2.0, 5.0};
  // Window 1: 1.0 (index 2), 1.5 (4) and 2.0 (7); the first value is an end.
  CHECK(local_minima(v, 1, 0.0) == std::vector<int32_t>{2, 4, 7});
  // Window 2: index 2 sees the 0.0 at the start (an end is no minimum but counts as a
  // neighbour) and index 4 the 1.0; 2.0 at 7 still wins its window.
  CHECK(local_minima(v, 2, 0.0) == std::vector<int32_t>{7});
  // A plateau is no minimum; neither is a dip smaller than the margin.
  const double flat[] = {2.0, 1.0, 1.0, 2.0, 1.0, 1.0 + 1e-9, 2.0};
  CHECK(local_minima(flat, 1, 0.0) == std::vector<int32_t>{4});
  CHECK(local_minima(flat, 1, 1e-6).empty());
}
