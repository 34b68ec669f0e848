// Tests of core/synthesis/pose_sampler: interpolation between frames, clamping and looping.

#include "core/synthesis/pose_sampler.h"

#include <doctest/doctest.h>

#include <cmath>

#include "tests/core/synthesis/synthesis_test_motions.h"
#include "tests/test_support.h"

namespace {

// Three frames, the root at x = 0, 1, 2 and turned by 0, 0.2, 0.4 rad about +y.
ks::Clip line_clip() {
  ks::Clip c = ks::test::dancer_clip(0, 3, 0, 0, 0);
  for (int f = 0; f < 3; ++f) {
    c.translations[static_cast<size_t>(f) * 3] = ks::Vec3(f, 0.9, 0);
    c.rotations[static_cast<size_t>(f) * 3] =
        ks::Quat(Eigen::AngleAxisd(0.2 * f, ks::Vec3::UnitY()));
  }
  return c;
}

}  // namespace

TEST_CASE("invalid clips and times are rejected with an error") {
  ks::SampledPose pose;
  ks::Clip c = line_clip();
  CHECK(ks::sample_clip(c, 0.0, ks::SampleWrap::clamp, pose).ok());
  CHECK_FALSE(ks::sample_clip(c, std::nan(""), ks::SampleWrap::clamp, pose).ok());
  ks::Clip empty = c;
  empty.frame_count = 0;
  CHECK_FALSE(ks::sample_clip(empty, 0.0, ks::SampleWrap::clamp, pose).ok());
  ks::Clip no_rate = c;
  no_rate.fps = 0.0;
  CHECK_FALSE(ks::sample_clip(no_rate, 0.0, ks::SampleWrap::clamp, pose).ok());
  ks::Clip short_data = c;
  short_data.rotations.pop_back();
  CHECK_FALSE(ks::sample_clip(short_data, 0.0, ks::SampleWrap::clamp, pose).ok());
}

TEST_CASE("poses between frames are interpolated, outside the clip clamped or wrapped") {
  const ks::Clip c = line_clip();
  ks::SampledPose pose;
  REQUIRE(ks::sample_clip(c, 0.5 / 30.0, ks::SampleWrap::clamp, pose).ok());
  CHECK(pose.translations[0].x() == doctest::Approx(0.5));
  CHECK(pose.rotations[0].angularDistance(ks::Quat(Eigen::AngleAxisd(0.1, ks::Vec3::UnitY()))) <
        1e-9);
  REQUIRE(ks::sample_clip(c, 10.0, ks::SampleWrap::clamp, pose).ok());
  CHECK(pose.translations[0].x() == doctest::Approx(2.0));
  REQUIRE(ks::sample_clip(c, -1.0, ks::SampleWrap::clamp, pose).ok());
  CHECK(pose.translations[0].x() == doctest::Approx(0.0));
  // Looping: frame position 2.5 lies between the last frame (x = 2) and the first (x = 0).
  REQUIRE(ks::sample_clip(c, 2.5 / 30.0, ks::SampleWrap::loop, pose).ok());
  CHECK(pose.translations[0].x() == doctest::Approx(1.0));
  REQUIRE(ks::sample_clip(c, -0.5 / 30.0, ks::SampleWrap::loop, pose).ok());
  CHECK(pose.translations[0].x() == doctest::Approx(1.0));
  CHECK(ks::sample_frame_position(c, 4.0 / 30.0, ks::SampleWrap::loop) == doctest::Approx(1.0));

  ks::Pose world;
  REQUIRE(ks::sample_world_pose(c, 1.0 / 30.0, ks::SampleWrap::clamp, pose, world).ok());
  REQUIRE(world.positions.size() == 3);
  CHECK(world.positions[0].x() == doctest::Approx(1.0));
}
