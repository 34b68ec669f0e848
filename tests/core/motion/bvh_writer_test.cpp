// BVH writing: what is written reads back to the same world positions.

#include <doctest/doctest.h>

#include <filesystem>

#include "core/motion/bvh.h"
#include "core/motion/clip_loader.h"
#include "core/motion/euler.h"
#include "core/motion/forward_kinematics.h"
#include "tests/test_support.h"

using namespace ks;

namespace {

double max_position_error(const Clip& a, const Clip& b) {
  REQUIRE(a.frame_count == b.frame_count);
  REQUIRE(a.joint_count() == b.joint_count());
  const std::vector<Vec3> pa = world_positions(a), pb = world_positions(b);
  double worst = 0;
  for (size_t i = 0; i < pa.size(); ++i) worst = std::max(worst, (pa[i] - pb[i]).norm());
  return worst;
}

// Writes a loaded clip (metres, native rate) and reads it back with the same scale.
void check_round_trip(const std::string& path, double units_per_metre) {
  LoadOptions keep_rate;
  keep_rate.fps = 0;
  Result<LoadedClip> loaded = load_clip(path, keep_rate);
  REQUIRE(loaded.ok());
  const Clip& clip = loaded->clip;
  Result<std::string> text = write_bvh(clip, {units_per_metre});
  REQUIRE(text.ok());
  Result<BvhData> back = parse_bvh(*text, "written.bvh");
  REQUIRE(back.ok());
  Clip re = clip_from_bvh(*back, "written.bvh");
  scale_clip(re, 1.0 / units_per_metre);
  CHECK(re.fps == doctest::Approx(clip.fps));
  CHECK(max_position_error(clip, re) <= 1e-4);
  for (size_t j = 0; j < clip.skeleton.joints.size(); ++j)
    CHECK(re.skeleton.joints[j].name == clip.skeleton.joints[j].name);
}

}  // namespace

TEST_CASE("round trip of a hand-made clip with mixed channel layouts") {
  const char* text =
      "HIERARCHY\nROOT R\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Yrotation "
      "Xrotation Zrotation\n"
      " JOINT A\n {\n  OFFSET 0 1 0\n  CHANNELS 1 Xrotation\n"
      "  JOINT B\n  {\n   OFFSET 0 1 0\n   CHANNELS 3 Yposition Zrotation Yrotation\n"
      "   End Site\n   {\n    OFFSET 0 0.5 0\n   }\n  }\n }\n"
      " JOINT C\n {\n  OFFSET 1 0 0\n  CHANNELS 0\n }\n}\n"
      "MOTION\nFrames: 3\nFrame Time: 0.04\n"
      "0 0 0 0 0 0 10 1 20 30\n0.1 0 0.2 170 89 -60 45 1.5 -100 95\n0.2 0.1 0.4 -170 -89 60 90 2 "
      "179 -95\n";
  Result<BvhData> d = parse_bvh(text, "mixed.bvh");
  REQUIRE(d.ok());
  Clip clip = clip_from_bvh(*d, "mixed.bvh");
  Result<std::string> written = write_bvh(clip);
  REQUIRE(written.ok());
  Result<BvhData> back = parse_bvh(*written, "written.bvh");
  REQUIRE(back.ok());
  Clip re = clip_from_bvh(*back, "written.bvh");
  CHECK(re.fps == 25.0);
  CHECK(max_position_error(clip, re) <= 1e-5);
  REQUIRE(re.skeleton.joints[2].end_site);
  CHECK((*re.skeleton.joints[2].end_site - Vec3(0, 0.5, 0)).norm() < 1e-12);
}

TEST_CASE("round trip of real files (CMU, Bandai) within 0.1 mm") {
  const std::string cmu = test::cmu_bvh("01_01.bvh");
  KS_REQUIRE_CMU();
  check_round_trip(cmu, 1.0 / 0.0254 * 0.45);
  const std::string boxing = test::cmu_bvh("Boxing_Toes.bvh");
  check_round_trip(boxing, 100.0);
  const std::string bandai =
      test::shared_mocap("bandai1/data/dataset-1_dance-short_normal_001.bvh");
  KS_REQUIRE_DATA(bandai);
  check_round_trip(bandai, 100.0);
}

TEST_CASE("joints stored out of nesting order are written nested, with their data in that order") {
  // Root R with children A (index 1) and C (index 3); B (index 2) is A's child... stored as
  // R, A, C, B so that a plain index walk would close A's scope too early.
  Clip clip;
  auto joint = [&](const char* name, int parent, Vec3 offset) {
    Joint j;
    j.name = name;
    j.parent = parent;
    j.offset = offset;
    j.channels = {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
    clip.skeleton.joints.push_back(j);
  };
  joint("R", -1, Vec3(0, 0, 0));
  joint("A", 0, Vec3(0, 1, 0));
  joint("C", 0, Vec3(1, 0, 0));
  joint("B", 1, Vec3(0, 1, 0));
  clip.fps = 30;
  clip.frame_count = 1;
  clip.translations = {Vec3(0, 0, 0), Vec3(0, 1, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  clip.rotations = {Quat::Identity(), axis_rotation(2, 90), Quat::Identity(), axis_rotation(0, 30)};
  Result<std::string> text = write_bvh(clip);
  REQUIRE(text.ok());
  Result<BvhData> back = parse_bvh(*text, "reordered.bvh");
  REQUIRE(back.ok());
  Clip re = clip_from_bvh(*back, "reordered.bvh");
  REQUIRE(re.joint_count() == 4);
  CHECK(re.skeleton.joints[2].name == "B");  // written depth first: R, A, B, C
  CHECK(re.skeleton.joints[2].parent == 1);
  Pose a, b;
  forward_kinematics(clip, 0, a);
  forward_kinematics(re, 0, b);
  CHECK((a.positions[3] - b.positions[2]).norm() < 1e-9);  // B
  CHECK((a.positions[2] - b.positions[3]).norm() < 1e-9);  // C

  clip.skeleton.joints[3].parent = -1;  // a second root cannot be written
  CHECK_FALSE(write_bvh(clip).ok());
  CHECK_FALSE(write_bvh(Clip{}).ok());
}

TEST_CASE("save_bvh writes the file atomically and reports unwritable paths") {
  const char* text =
      "HIERARCHY\nROOT R\n{\n OFFSET 0 0 0\n CHANNELS 3 Xposition Yposition Zposition\n}\n"
      "MOTION\nFrames: 1\nFrame Time: 0.1\n1 2 3\n";
  Result<BvhData> d = parse_bvh(text, "one.bvh");
  REQUIRE(d.ok());
  Clip clip = clip_from_bvh(*d, "one.bvh");
  const std::string path = test::temp_path("save_test.bvh");
  REQUIRE(save_bvh(clip, path).ok());
  Result<BvhData> back = read_bvh(path);
  REQUIRE(back.ok());
  Pose pose;
  forward_kinematics(clip_from_bvh(*back, path), 0, pose);
  CHECK(pose.positions[0] == Vec3(1, 2, 3));
  std::filesystem::remove(path);
  Status bad = save_bvh(clip, "/nonexistent-folder/x.bvh");
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.error().message.find("/nonexistent-folder/x.bvh") != std::string::npos);
}
