// Frame selection for exports: every invalid clip, range and rate is refused with a message;
// valid ones copy exactly the chosen frames and resample only when asked.

#include <doctest/doctest.h>

#include <limits>

#include "core/io/export_frames.h"

using namespace ks;

namespace {

// Two joints, `frames` frames; the root moves 1 cm in x per frame, the child turns 1 degree.
Clip ramp(int frames) {
  Clip clip;
  clip.name = "ramp";
  clip.fps = 30;
  clip.frame_count = frames;
  clip.skeleton.joints = {{"root", -1, Vec3::Zero(), {}, {}}, {"tip", 0, Vec3(0, 1, 0), {}, {}}};
  for (int f = 0; f < frames; ++f) {
    clip.translations.push_back(Vec3(0.01 * f, 0, 0));
    clip.translations.push_back(Vec3(0, 1, 0));
    clip.rotations.push_back(Quat::Identity());
    clip.rotations.push_back(Quat(Eigen::AngleAxisd(f * EIGEN_PI / 180, Vec3::UnitZ())));
  }
  return clip;
}

}  // namespace

TEST_CASE("invalid clips, ranges and rates are refused, naming what was given") {
  const Clip good = ramp(10);
  CHECK(validate_clip(good, "x").ok());
  auto message = [](const Result<Clip>& r) { return r ? std::string() : r.error().message; };

  Clip no_frames = ramp(0);
  CHECK(message(select_frames(no_frames, {}, "a.bvh")) == "a.bvh: the clip has no frames");
  CHECK(message(select_frames(Clip{}, {}, "a.bvh")) == "a.bvh: the clip has no joints");
  Clip bad_fps = good;
  bad_fps.fps = std::numeric_limits<double>::infinity();
  CHECK(!select_frames(bad_fps, {}, "a.bvh"));
  Clip missing = good;
  missing.translations.resize(5);
  CHECK(message(select_frames(missing, {}, "a.bvh")).find("expected 20") != std::string::npos);
  Clip orphan = good;
  orphan.skeleton.joints[0].parent = 1;
  CHECK(!select_frames(orphan, {}, "a.bvh"));

  for (FrameSelection s : {FrameSelection{-1, 5, 0}, FrameSelection{6, 5, 0},
                           FrameSelection{0, 10, 0}, FrameSelection{10, -1, 0}}) {
    CAPTURE(s.first);
    CAPTURE(s.last);
    CHECK(message(select_frames(good, s, "a.bvh")).find("a.bvh: frame range") == 0);
  }
  for (double fps : {-30.0, 1e6, std::numeric_limits<double>::quiet_NaN()}) {
    CAPTURE(fps);
    CHECK(message(select_frames(good, {0, -1, fps}, "a.bvh")).find("a.bvh: frame rate") == 0);
  }
}

TEST_CASE("a range copies exactly its frames, and a rate resamples them") {
  const Clip clip = ramp(10);
  Result<Clip> all = select_frames(clip, {}, "ramp");
  REQUIRE(all.ok());
  CHECK(all->frame_count == 10);
  CHECK(all->translations == clip.translations);

  Result<Clip> part = select_frames(clip, {3, 6, 0}, "ramp");
  REQUIRE(part.ok());
  CHECK(part->frame_count == 4);
  CHECK(part->fps == 30);
  CHECK(part->translation(0, 0).x() == doctest::Approx(0.03));
  CHECK(part->translation(3, 0).x() == doctest::Approx(0.06));
  CHECK(part->rotation(3, 1).angularDistance(clip.rotation(6, 1)) < 1e-12);

  // Frames 3..6 span 0.1 s: at 60 fps that is 7 frames, the odd ones halfway between.
  Result<Clip> fast = select_frames(clip, {3, 6, 60}, "ramp");
  REQUIRE(fast.ok());
  CHECK(fast->frame_count == 7);
  CHECK(fast->fps == 60);
  CHECK(fast->translation(1, 0).x() == doctest::Approx(0.035));
  CHECK(fast->rotation(1, 1).angularDistance(
            Quat(Eigen::AngleAxisd(3.5 * EIGEN_PI / 180, Vec3::UnitZ()))) < 1e-9);
}
