// The joint-map fix-it logic: which roles a skeleton misses, which joints a role's picker offers
// first, and the overrides the picks amount to, end to end on a CMU file whose left wrist was
// renamed beyond recognition: it fails to load, the editor's picks make it load. Last, the
// editor window drawn headless only offers "Apply" once every part has its own joint.

#include "ui/joint_map_fixit.h"

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <imgui.h>

#include "core/motion/bvh.h"
#include "core/motion/clip_loader.h"
#include "tests/test_support.h"
#include "ui/joint_map_editor.h"

using namespace ks;
using namespace ks::ui;

namespace {

// Boxing_Toes.bvh with its LeftWrist renamed "Bone7", written to a temporary file.
std::string renamed_wrist_file() {
  std::ifstream in(test::cmu_bvh("Boxing_Toes.bvh"));
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const size_t at = s.find("JOINT LeftWrist");
  REQUIRE(at != std::string::npos);
  s.replace(at, std::string("JOINT LeftWrist").size(), "JOINT Bone7");
  const std::string path = test::temp_path("renamed_wrist.bvh");
  std::ofstream(path) << s;
  return path;
}

}  // namespace

TEST_CASE("names: a role's own words and side score highest, the other side scores 0") {
  CHECK(role_name_similarity("LeftHand", Role::l_hand) > 0.9);
  CHECK(role_name_similarity("LeftWrist", Role::l_hand) >
        role_name_similarity("LeftArm", Role::l_hand));
  CHECK(role_name_similarity("RightHand", Role::l_hand) == 0.0);
  CHECK(role_name_similarity("hand_r", Role::l_hand) == 0.0);
  CHECK(role_name_similarity("LHand", Role::l_hand) > 0.9);
  CHECK(role_name_similarity("L_Foot", Role::l_foot) > 0.9);
  CHECK(role_name_similarity("Head", Role::head) > role_name_similarity("LeftHand", Role::head));
  CHECK(role_name_similarity("Hips", Role::pelvis) > role_name_similarity("Spine", Role::pelvis));
  CHECK(role_name_similarity("Bone7", Role::l_hand) < 0.2);
}

TEST_CASE("missing and duplicate roles") {
  std::array<int, kRoleCount> joints{};
  for (int r = 0; r < kRoleCount; ++r) joints[static_cast<size_t>(r)] = r;
  CHECK(missing_roles(joints).empty());
  CHECK(duplicate_roles(joints).empty());
  joints[static_cast<size_t>(Role::l_hand)] = -1;
  joints[static_cast<size_t>(Role::r_foot)] = 0;  // the pelvis's joint
  CHECK(missing_roles(joints) == std::vector<Role>{Role::l_hand});
  CHECK(duplicate_roles(joints) == std::vector<Role>{Role::r_foot});
}

TEST_CASE("a complete CMU file needs no fix") {
  KS_REQUIRE_CMU();
  Result<JointMapFix> fix = make_joint_map_fix(test::cmu_bvh("01_01.bvh"));
  REQUIRE(fix.ok());
  CHECK(missing_roles(fix->chosen).empty());
  CHECK(joint_map_fix_ready(*fix));
  CHECK(joint_map_fix_overrides(*fix).joints.empty());
  CHECK_FALSE(joint_map_fixable(test::cmu_bvh("01_01.bvh")));
  // Not a BVH file at all: the reader's error, and nothing the editor could fix.
  const std::string junk = test::temp_path("junk.bvh");
  std::ofstream(junk) << "HIERARCHY\nROOT";
  CHECK_FALSE(make_joint_map_fix(junk).ok());
  CHECK_FALSE(joint_map_fixable(junk));
  CHECK_FALSE(joint_map_fixable(test::temp_path("no_such_file.bvh")));
}

TEST_CASE("renamed wrist: the file fails, the picks make it load with the picked joints") {
  KS_REQUIRE_CMU();
  const std::string path = renamed_wrist_file();
  Result<LoadedClip> failed = load_clip(path);
  REQUIRE_FALSE(failed.ok());
  CHECK(failed.error().message.find("l_hand") != std::string::npos);
  CHECK(joint_map_fixable(path));

  Result<JointMapFix> made = make_joint_map_fix(path);
  REQUIRE(made.ok());
  JointMapFix fix = std::move(*made);
  const std::vector<Role> missing = missing_roles(fix.chosen);
  CHECK(std::find(missing.begin(), missing.end(), Role::l_hand) != missing.end());
  CHECK_FALSE(joint_map_fix_ready(fix));
  const Skeleton& s = fix.skeleton;
  // The pickers offer the likely joints first.
  CHECK(candidate_joints(s, Role::l_elbow).front() == s.find("LeftElbow"));
  CHECK(candidate_joints(s, Role::l_shoulder).front() == s.find("LeftShoulder"));
  CHECK(candidate_joints(s, Role::l_hand).size() == s.joints.size());
  for (Role r : missing) {
    const int j = candidate_joints(s, r).front();
    fix.chosen[static_cast<size_t>(r)] = j;
  }
  fix.chosen[static_cast<size_t>(Role::l_hand)] = s.find("Bone7");
  REQUIRE(joint_map_fix_ready(fix));
  const JointMapOverrides overrides = joint_map_fix_overrides(fix);
  CHECK(overrides.joints.at(Role::l_hand) == "Bone7");

  LoadOptions options;
  options.overrides = overrides;
  Result<LoadedClip> loaded = load_clip(path, options);
  REQUIRE_MESSAGE(loaded.ok(), (loaded.ok() ? "" : loaded.error().message));
  CHECK(loaded->map.joint == fix.chosen);
  std::filesystem::remove(path);
}

// Clicks down the left edge of the window (the part names and the buttons, never a picker)
// from top to bottom, and returns the first Apply or close asked for.
TEST_CASE("editor drawn headless: Apply only once every part has its own joint") {
  KS_REQUIRE_CMU();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.DisplaySize = ImVec2(900.0f, 900.0f);
  io.DeltaTime = 1.0f / 60.0f;
  unsigned char* pixels = nullptr;
  int tw = 0, th = 0;
  io.Fonts->GetTexDataAsRGBA32(&pixels, &tw, &th);
  const std::string path = renamed_wrist_file();
  Result<JointMapFix> made = make_joint_map_fix(path);
  REQUIRE(made.ok());
  JointMapFix fix = std::move(*made);

  auto sweep = [&](bool& open) {
    JointMapEditorAction found;
    // Below the title bar, whose arrow would fold the window.
    for (float y = 30.0f; y < 900.0f && open; y += 4.0f) {
      for (bool down : {false, true, false}) {
        io.MousePos = ImVec2(14.0f, y);
        io.MouseDown[0] = down;
        ImGui::NewFrame();
        ImGui::SetNextWindowCollapsed(false);
        JointMapEditorAction a = draw_joint_map_editor(fix, open);
        // The editor opens centred; the sweep wants it in the corner.
        if (open) ImGui::SetWindowPos("###joint_map_editor", ImVec2(0, 0));
        ImGui::Render();
        if (a.apply || a.closed) return a;
      }
    }
    return found;
  };
  bool open = true;
  JointMapEditorAction a = sweep(open);
  // With parts missing, Apply is disabled: clicking it does nothing, the window stays.
  CHECK_FALSE(a.apply);
  CHECK_FALSE(a.closed);
  CHECK(open);

  for (Role r : missing_roles(fix.chosen)) {
    fix.chosen[static_cast<size_t>(r)] = candidate_joints(fix.skeleton, r).front();
  }
  fix.chosen[static_cast<size_t>(Role::l_hand)] = fix.skeleton.find("Bone7");
  REQUIRE(joint_map_fix_ready(fix));
  a = sweep(open);
  CHECK(a.apply);
  CHECK(a.path == path);
  CHECK(a.overrides.joints.at(Role::l_hand) == "Bone7");
  CHECK_FALSE(open);
  ImGui::DestroyContext();
  std::filesystem::remove(path);
}
