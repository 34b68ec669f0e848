// Resampling to 30 fps.

#include <doctest/doctest.h>

#include "core/motion/forward_kinematics.h"
#include "core/motion/resample.h"

using namespace ks;

namespace {

// One root joint moving along x at `speed` m/s and turning about y at `turn` deg/s.
Clip moving_root(double fps, int frames, double speed, double turn) {
  Clip c;
  Joint root;
  root.name = "root";
  c.skeleton.joints.push_back(root);
  Joint child;
  child.name = "child";
  child.parent = 0;
  child.offset = Vec3(0, 0, 1);
  c.skeleton.joints.push_back(child);
  c.fps = fps;
  c.frame_count = frames;
  for (int f = 0; f < frames; ++f) {
    const double t = f / fps;
    c.translations.push_back(Vec3(speed * t, 1, 0));
    c.rotations.push_back(Quat(Eigen::AngleAxisd(turn * t * EIGEN_PI / 180, Vec3::UnitY())));
    c.translations.push_back(child.offset);
    c.rotations.push_back(Quat::Identity());
  }
  return c;
}

}  // namespace

TEST_CASE("a clip already at 30 fps and an empty clip come back unchanged") {
  Clip c = moving_root(30, 10, 1, 0);
  Clip r = resample(c);
  CHECK(r.frame_count == 10);
  CHECK(r.translations == c.translations);
  CHECK(resample(Clip{}).frame_count == 0);
}

TEST_CASE("60 -> 30 fps keeps every other frame exactly") {
  Clip c = moving_root(60, 121, 1.5, 45);
  Clip r = resample(c);
  REQUIRE(r.frame_count == 61);
  CHECK(r.fps == 30);
  for (int k = 0; k < r.frame_count; ++k) {
    CHECK((r.translation(k, 0) - c.translation(2 * k, 0)).norm() < 1e-12);
    CHECK(r.rotation(k, 0).angularDistance(c.rotation(2 * k, 0)) < 1e-12);
  }
}

TEST_CASE("120 -> 30 fps low-passes but keeps linear and uniform motion exact") {
  // 2 s at 120 fps: 241 frames -> 61 frames at 30 fps; sample k is at t = k / 30.
  Clip c = moving_root(120, 241, 2.0, 30);
  Clip r = resample(c);
  REQUIRE(r.frame_count == 61);
  for (int k = 0; k < r.frame_count; ++k) {
    const double t = k / 30.0;
    CHECK((r.translation(k, 0) - Vec3(2.0 * t, 1, 0)).norm() < 1e-9);
    // A uniform turn is linear in angle; averaging quaternions over +-6 source frames of a
    // 30 deg/s turn bends it by far less than 1e-6 rad.
    const Quat expected(Eigen::AngleAxisd(30 * t * EIGEN_PI / 180, Vec3::UnitY()));
    CHECK(r.rotation(k, 0).angularDistance(expected) < 1e-6);
  }
}

TEST_CASE("100 -> 30 fps interpolates between source frames") {
  // 1 s at 100 fps (101 frames) -> 31 frames; frame 1 at t = 1/30 lies between source 3 and 4.
  Clip c = moving_root(100, 101, 1.0, 0);
  Clip r = resample(c);
  REQUIRE(r.frame_count == 31);
  CHECK(r.translation(1, 0).x() == doctest::Approx(1.0 / 30).epsilon(1e-9));
  CHECK(r.translation(30, 0).x() == doctest::Approx(1.0).epsilon(1e-9));
}

TEST_CASE("the low-pass removes a 120 fps jitter that plain decimation would keep") {
  Clip c = moving_root(120, 241, 0, 0);
  for (int f = 0; f < c.frame_count; ++f) c.translations[2 * f].z() = (f % 2 ? 0.01 : -0.01);
  Clip r = resample(c);
  // Away from the ends (where point reflection folds the jitter back) it is gone.
  for (int k = 2; k + 2 < r.frame_count; ++k) CHECK(std::abs(r.translation(k, 0).z()) < 1e-4);
}
