// Canonical joint map from the namings of real datasets, built here as skeletons.

#include <doctest/doctest.h>

#include "core/motion/bvh.h"
#include "core/motion/joint_map.h"
#include "tests/test_support.h"

using namespace ks;

namespace {

// Builds a skeleton from (name, parent name) pairs in depth-first order.
Skeleton skeleton(std::initializer_list<std::pair<const char*, const char*>> joints) {
  Skeleton s;
  for (auto [name, parent] : joints) {
    Joint j;
    j.name = name;
    j.parent = parent ? s.find(parent) : -1;
    j.offset = Vec3(0, 1, 0);
    s.joints.push_back(j);
  }
  return s;
}

// Checks that every role maps to the expected joint name (in kRoleCount order).
void check_map(const Skeleton& s, const std::array<const char*, kRoleCount>& expected) {
  Result<JointMap> m = map_joints(s);
  REQUIRE_MESSAGE(m.ok(), (m.ok() ? "" : m.error().message));
  for (int r = 0; r < kRoleCount; ++r) {
    CAPTURE(role_name(static_cast<Role>(r)));
    CHECK(s.joints[m->joint[r]].name == std::string(expected[r]));
  }
}

}  // namespace

TEST_CASE("an incomplete skeleton is an error listing the missing roles") {
  Skeleton s = skeleton({{"Hips", nullptr}, {"Spine", "Hips"}, {"Head", "Spine"}});
  Result<JointMap> m = map_joints(s);
  REQUIRE_FALSE(m.ok());
  CHECK(m.error().message.find("l_hand") != std::string::npos);
  CHECK(m.error().message.find("r_foot") != std::string::npos);
  CHECK(m.error().message.find("head") == std::string::npos);  // found, so not listed
  CHECK_FALSE(map_joints(Skeleton{}).ok());
}

TEST_CASE("Bandai naming (Hand_L, UpperArm_L, UpperLeg_L under joint_Root)") {
  Skeleton s = skeleton({{"joint_Root", nullptr},
                         {"Hips", "joint_Root"},
                         {"Spine", "Hips"},
                         {"Chest", "Spine"},
                         {"Neck", "Chest"},
                         {"Head", "Neck"},
                         {"Shoulder_L", "Chest"},
                         {"UpperArm_L", "Shoulder_L"},
                         {"LowerArm_L", "UpperArm_L"},
                         {"Hand_L", "LowerArm_L"},
                         {"Shoulder_R", "Chest"},
                         {"UpperArm_R", "Shoulder_R"},
                         {"LowerArm_R", "UpperArm_R"},
                         {"Hand_R", "LowerArm_R"},
                         {"UpperLeg_L", "Hips"},
                         {"LowerLeg_L", "UpperLeg_L"},
                         {"Foot_L", "LowerLeg_L"},
                         {"Toes_L", "Foot_L"},
                         {"UpperLeg_R", "Hips"},
                         {"LowerLeg_R", "UpperLeg_R"},
                         {"Foot_R", "LowerLeg_R"},
                         {"Toes_R", "Foot_R"}});
  check_map(s, {"Hips", "Chest", "Neck", "Head", "UpperArm_L", "UpperArm_R", "LowerArm_L",
                "LowerArm_R", "Hand_L", "Hand_R", "UpperLeg_L", "UpperLeg_R", "LowerLeg_L",
                "LowerLeg_R", "Foot_L", "Foot_R"});
}

TEST_CASE("Mixamo naming with prefix, finger joints and twist helpers") {
  Skeleton s = skeleton({{"mixamorig:Hips", nullptr},
                         {"mixamorig:Spine", "mixamorig:Hips"},
                         {"mixamorig:Spine1", "mixamorig:Spine"},
                         {"mixamorig:Spine2", "mixamorig:Spine1"},
                         {"mixamorig:Neck", "mixamorig:Spine2"},
                         {"mixamorig:Head", "mixamorig:Neck"},
                         {"mixamorig:HeadTop_End", "mixamorig:Head"},
                         {"mixamorig:LeftShoulder", "mixamorig:Spine2"},
                         {"mixamorig:LeftArm", "mixamorig:LeftShoulder"},
                         {"mixamorig:LeftForeArm", "mixamorig:LeftArm"},
                         {"mixamorig:LeftForeArmTwist", "mixamorig:LeftForeArm"},
                         {"mixamorig:LeftHand", "mixamorig:LeftForeArmTwist"},
                         {"mixamorig:LeftHandIndex1", "mixamorig:LeftHand"},
                         {"mixamorig:RightShoulder", "mixamorig:Spine2"},
                         {"mixamorig:RightArm", "mixamorig:RightShoulder"},
                         {"mixamorig:RightForeArm", "mixamorig:RightArm"},
                         {"mixamorig:RightHand", "mixamorig:RightForeArm"},
                         {"mixamorig:RightHandThumb1", "mixamorig:RightHand"},
                         {"mixamorig:LeftUpLeg", "mixamorig:Hips"},
                         {"mixamorig:LeftLeg", "mixamorig:LeftUpLeg"},
                         {"mixamorig:LeftFoot", "mixamorig:LeftLeg"},
                         {"mixamorig:LeftToeBase", "mixamorig:LeftFoot"},
                         {"mixamorig:RightUpLeg", "mixamorig:Hips"},
                         {"mixamorig:RightLeg", "mixamorig:RightUpLeg"},
                         {"mixamorig:RightFoot", "mixamorig:RightLeg"},
                         {"mixamorig:RightToeBase", "mixamorig:RightFoot"}});
  check_map(s, {"mixamorig:Hips", "mixamorig:Spine2", "mixamorig:Neck", "mixamorig:Head",
                "mixamorig:LeftArm", "mixamorig:RightArm", "mixamorig:LeftForeArm",
                "mixamorig:RightForeArm", "mixamorig:LeftHand", "mixamorig:RightHand",
                "mixamorig:LeftUpLeg", "mixamorig:RightUpLeg", "mixamorig:LeftLeg",
                "mixamorig:RightLeg", "mixamorig:LeftFoot", "mixamorig:RightFoot"});
}

TEST_CASE(
    "100STYLE naming (Chest..Chest4, Collar, Shoulder, Elbow, Wrist, Hip, Knee, Ankle, Toe)") {
  Skeleton s = skeleton({{"Hips", nullptr},
                         {"Chest", "Hips"},
                         {"Chest2", "Chest"},
                         {"Chest3", "Chest2"},
                         {"Chest4", "Chest3"},
                         {"Neck", "Chest4"},
                         {"Head", "Neck"},
                         {"RightCollar", "Chest4"},
                         {"RightShoulder", "RightCollar"},
                         {"RightElbow", "RightShoulder"},
                         {"RightWrist", "RightElbow"},
                         {"LeftCollar", "Chest4"},
                         {"LeftShoulder", "LeftCollar"},
                         {"LeftElbow", "LeftShoulder"},
                         {"LeftWrist", "LeftElbow"},
                         {"RightHip", "Hips"},
                         {"RightKnee", "RightHip"},
                         {"RightAnkle", "RightKnee"},
                         {"RightToe", "RightAnkle"},
                         {"LeftHip", "Hips"},
                         {"LeftKnee", "LeftHip"},
                         {"LeftAnkle", "LeftKnee"},
                         {"LeftToe", "LeftAnkle"}});
  check_map(s, {"Hips", "Chest4", "Neck", "Head", "LeftShoulder", "RightShoulder", "LeftElbow",
                "RightElbow", "LeftWrist", "RightWrist", "LeftHip", "RightHip", "LeftKnee",
                "RightKnee", "LeftAnkle", "RightAnkle"});
}

TEST_CASE("DanceDB naming (LeftUpLeg, LeftArm, LeftForeArm, fingers, two neck joints)") {
  Skeleton s = skeleton({{"Hips", nullptr},
                         {"Spine", "Hips"},
                         {"Spine1", "Spine"},
                         {"Spine2", "Spine1"},
                         {"Spine3", "Spine2"},
                         {"Neck", "Spine3"},
                         {"Neck1", "Neck"},
                         {"Head", "Neck1"},
                         {"LeftShoulder", "Spine3"},
                         {"LeftArm", "LeftShoulder"},
                         {"LeftForeArm", "LeftArm"},
                         {"LeftHand", "LeftForeArm"},
                         {"LeftHandThumb1", "LeftHand"},
                         {"LeftHandIndex1", "LeftHand"},
                         {"RightShoulder", "Spine3"},
                         {"RightArm", "RightShoulder"},
                         {"RightForeArm", "RightArm"},
                         {"RightHand", "RightForeArm"},
                         {"RightHandPinky1", "RightHand"},
                         {"LeftUpLeg", "Hips"},
                         {"LeftLeg", "LeftUpLeg"},
                         {"LeftFoot", "LeftLeg"},
                         {"LeftToeBase", "LeftFoot"},
                         {"RightUpLeg", "Hips"},
                         {"RightLeg", "RightUpLeg"},
                         {"RightFoot", "RightLeg"},
                         {"RightToeBase", "RightFoot"}});
  check_map(s, {"Hips", "Spine3", "Neck", "Head", "LeftArm", "RightArm", "LeftForeArm",
                "RightForeArm", "LeftHand", "RightHand", "LeftUpLeg", "RightUpLeg", "LeftLeg",
                "RightLeg", "LeftFoot", "RightFoot"});
}

TEST_CASE("user overrides win, and an override naming no joint is an error") {
  Skeleton s = skeleton({{"root", nullptr},
                         {"torso", "root"},
                         {"skull", "torso"},
                         {"l_up", "torso"},
                         {"l_lo", "l_up"},
                         {"l_wr", "l_lo"},
                         {"r_up", "torso"},
                         {"r_lo", "r_up"},
                         {"r_wr", "r_lo"},
                         {"LeftHip", "root"},
                         {"LeftKnee", "LeftHip"},
                         {"LeftFoot", "LeftKnee"},
                         {"RightHip", "root"},
                         {"RightKnee", "RightHip"},
                         {"RightFoot", "RightKnee"}});
  Result<JointMapOverrides> o = parse_joint_map_overrides(
      R"({"head": "skull", "neck": "skull", "chest": "torso", "l_hand": "l_wr", "r_hand": "r_wr"})",
      "map.json");
  REQUIRE(o.ok());
  // neck reuses the head joint on purpose: overrides are taken as given.
  Result<JointMap> m = map_joints(s, *o);
  REQUIRE_MESSAGE(m.ok(), (m.ok() ? "" : m.error().message));
  CHECK(s.joints[(*m)[Role::l_elbow]].name == "l_lo");
  CHECK(s.joints[(*m)[Role::r_shoulder]].name == "r_up");
  CHECK(s.joints[(*m)[Role::pelvis]].name == "root");

  Result<JointMapOverrides> bad =
      parse_joint_map_overrides(R"({"l_hand": "NoSuchJoint"})", "map.json");
  REQUIRE(bad.ok());
  Result<JointMap> e = map_joints(s, *bad);
  REQUIRE_FALSE(e.ok());
  CHECK(e.error().message.find("NoSuchJoint") != std::string::npos);
  CHECK_FALSE(parse_joint_map_overrides(R"({"wing": "x"})", "map.json").ok());
  CHECK_FALSE(parse_joint_map_overrides("[1, 2", "map.json").ok());
  CHECK_FALSE(parse_joint_map_overrides(R"({"head": 3})", "map.json").ok());
}

TEST_CASE("the CMU files map all roles (Spine1 is the chest, the first Neck the neck)") {
  KS_REQUIRE_CMU();
  Result<BvhData> d = read_bvh(test::cmu_bvh("01_01.bvh"));
  REQUIRE(d.ok());
  check_map(d->skeleton, {"Hips", "Spine1", "Neck", "Head", "LeftArm", "RightArm", "LeftForeArm",
                          "RightForeArm", "LeftHand", "RightHand", "LeftUpLeg", "RightUpLeg",
                          "LeftLeg", "RightLeg", "LeftFoot", "RightFoot"});
}
