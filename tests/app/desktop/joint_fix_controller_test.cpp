// Joint fixing in the desktop program: the one joint map the analysis takes from the fixes
// (only when they agree and every clip has their joints), files that are not in the failed
// list, and which failed files the editor can fix.

#include "app/desktop/joint_fix_controller.h"

#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "app/desktop/clip_library.h"
#include "tests/test_support.h"

using ks::desktop::ClipLibrary;
using ks::desktop::JointFixController;

namespace {

// A loaded clip whose skeleton has joints of these names (nothing else matters here).
ks::LoadedClip clip_with(const std::vector<std::string>& names) {
  ks::LoadedClip loaded;
  for (const std::string& name : names) {
    ks::Joint joint;
    joint.name = name;
    loaded.clip.skeleton.joints.push_back(joint);
  }
  return loaded;
}

ks::JointMapOverrides picks(ks::Role role, const std::string& name) {
  ks::JointMapOverrides o;
  o.joints[role] = name;
  return o;
}

}  // namespace

TEST_CASE("the analysis takes the fixes only when they agree and every clip has their joints") {
  JointFixController joints;
  ClipLibrary library;  // the files are not in its failed list: only the picks are kept
  CHECK(joints.apply("/a.bvh", picks(ks::Role::l_hand, "LWrist"), library).added == -1);
  CHECK(joints.apply("/b.bvh", picks(ks::Role::head, "Skull"), library).problem.empty());
  CHECK(joints.fixes().size() == 2);

  const std::vector<ks::LoadedClip> both{clip_with({"LWrist", "Skull"}),
                                         clip_with({"Skull", "LWrist", "Hips"})};
  const ks::JointMapOverrides merged = joints.analysis_overrides(both);
  REQUIRE(merged.joints.size() == 2);
  CHECK(merged.joints.at(ks::Role::l_hand) == "LWrist");
  CHECK(merged.joints.at(ks::Role::head) == "Skull");

  // A clip without one of the joints would fail to map: no overrides at all.
  const std::vector<ks::LoadedClip> missing{clip_with({"LWrist", "Skull"}), clip_with({"Hips"})};
  CHECK(joints.analysis_overrides(missing).joints.empty());

  // Two fixes that pick different joints for the same part disagree: none.
  joints.apply("/c.bvh", picks(ks::Role::head, "Head"), library);
  CHECK(joints.analysis_overrides(both).joints.empty());
}

TEST_CASE("failed files: which ones the editor can fix, read once each") {
  KS_REQUIRE_CMU();
  ClipLibrary library;
  const std::string garbage = ks::test::test_data("bad/binary_garbage.bvh");
  library.add({garbage});
  REQUIRE(library.failed().size() == 1);
  JointFixController joints;
  joints.refresh(library.failed());
  REQUIRE(joints.fixable().size() == 1);
  CHECK(joints.fixable()[0] == 0);  // not BVH at all: nothing to pick joints from
  joints.refresh(library.failed());
  CHECK(joints.fixable().size() == 1);

  // A file that cannot be read cannot be opened in the editor either.
  CHECK_FALSE(joints.open(garbage).ok());
  CHECK(joints.editing() == nullptr);

  // A readable clip opens; closing the window forgets it.
  REQUIRE(joints.open(ks::test::cmu_bvh("01_01.bvh")).ok());
  REQUIRE(joints.editing() != nullptr);
  CHECK(joints.window_open());
  joints.close_if_done();
  CHECK(joints.editing() != nullptr);
  joints.window_open() = false;
  joints.close_if_done();
  CHECK(joints.editing() == nullptr);
}
