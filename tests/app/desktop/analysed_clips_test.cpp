// The loaded clip of each analysed entry: by file however it is spelled, a mirrored copy
// mirrored again from its file's clip, and an error naming the file when it cannot be had.

#include "app/desktop/analysed_clips.h"

#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "core/motion/forward_kinematics.h"
#include "tests/test_support.h"

using ks::desktop::AnalysedClipFinder;

TEST_CASE("an analysed entry finds its file's clip, a mirrored copy that clip's mirror") {
  KS_REQUIRE_CMU();
  const std::string file = ks::test::cmu_bvh("01_01.bvh");
  ks::Result<ks::LoadedClip> loaded = ks::load_clip(file);
  REQUIRE(loaded.ok());
  const std::vector<ks::LoadedClip> clips = {*loaded};
  // The same file spelled with a detour through its folder.
  const std::vector<std::string> paths = {std::string(KS_CMU_BVH) + "/../BVH/01_01.bvh"};
  const AnalysedClipFinder finder(clips, paths);

  ks::LibraryClip entry{file, "01_01", loaded->clip.frame_count, 120.0, 0.056, false};
  ks::Result<ks::LoadedClip> plain = finder.find(entry);
  REQUIRE_MESSAGE(plain.ok(), (plain ? "" : plain.error().message));
  CHECK(plain->clip.name == "01_01");
  CHECK(plain->clip.rotations == loaded->clip.rotations);

  entry.mirror = true;
  ks::Result<ks::LoadedClip> copy = finder.find(entry);
  REQUIRE_MESSAGE(copy.ok(), (copy ? "" : copy.error().message));
  CHECK(copy->clip.name == "01_01 (mirror)");
  CHECK(copy->map.joint == loaded->map.joint);
  // The copy's left hand is where the clip's right hand was, reflected in x.
  ks::Pose a, b;
  ks::forward_kinematics(loaded->clip, 100, a);
  ks::forward_kinematics(copy->clip, 100, b);
  const ks::Vec3 right = a.positions[loaded->map[ks::Role::r_hand]];
  const ks::Vec3 left = b.positions[loaded->map[ks::Role::l_hand]];
  CHECK((left - ks::Vec3(-right.x(), right.y(), right.z())).norm() < 1e-9);

  entry.frames += 1;
  ks::Result<ks::LoadedClip> longer = finder.find(entry);
  REQUIRE_FALSE(longer.ok());
  CHECK(longer.error().message.find("the analysed clip " + file + " has") == 0);
  entry.path = ks::test::cmu_bvh("01_03.bvh");
  ks::Result<ks::LoadedClip> missing = finder.find(entry);
  REQUIRE_FALSE(missing.ok());
  CHECK(missing.error().message == "the analysed clip " + entry.path + " is not loaded");
}
