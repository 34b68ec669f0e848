// Mirrored clips on hand-made skeletons: what cannot be mirrored, a pose worked out by hand, the
// root path, and mirroring twice; on a rig that mirrors its right side's frames, the rig keeps
// its skeleton. Every mirrored position is checked against its definition P'_j = M P_σ(j).

#include <doctest/doctest.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "core/motion/clip_loader.h"
#include "core/motion/forward_kinematics.h"
#include "core/motion/joint_names.h"
#include "core/motion/mirror.h"
#include "tests/test_support.h"

using namespace ks;

namespace {

struct Bone {
  std::string name;
  std::string parent;
  Vec3 offset;
  std::optional<Vec3> end_site = std::nullopt;
};

// A clip of `frames` frames of the rest pose: offsets as translations, no rotation.
Clip clip_of(const std::vector<Bone>& bones, int frames) {
  Clip c;
  c.name = "hand-made";
  c.frame_count = frames;
  for (const Bone& b : bones) {
    Joint j;
    j.name = b.name;
    j.parent = b.parent.empty() ? -1 : c.skeleton.find(b.parent);
    REQUIRE((b.parent.empty() || j.parent >= 0));
    j.offset = b.offset;
    j.end_site = b.end_site;
    j.channels = {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
    if (j.parent < 0)
      j.channels.insert(j.channels.begin(),
                        {Channel::Xposition, Channel::Yposition, Channel::Zposition});
    c.skeleton.joints.push_back(j);
  }
  for (int f = 0; f < frames; ++f) {
    for (const Joint& j : c.skeleton.joints) {
      c.translations.push_back(j.offset);
      c.rotations.push_back(Quat::Identity());
    }
  }
  return c;
}

int joint(const Clip& c, const std::string& name) {
  const int j = c.skeleton.find(name);
  REQUIRE_MESSAGE(j >= 0, name);
  return j;
}

Quat& rotation(Clip& c, int frame, const std::string& name) {
  return c.rotations[static_cast<size_t>(frame) * c.joint_count() + joint(c, name)];
}

Vec3& translation(Clip& c, int frame, const std::string& name) {
  return c.translations[static_cast<size_t>(frame) * c.joint_count() + joint(c, name)];
}

Quat about(const Vec3& axis, double degrees) {
  return Quat(Eigen::AngleAxisd(degrees * test::kDegree, axis.normalized()));
}

// A T-posed dancer whose joint frames are the world's (as CMU files write them): y up, facing
// +z, left at +x. Side names in four spellings, and a thumb on each hand whose name has none.
std::vector<Bone> t_pose() {
  std::vector<Bone> b = {
      {"Hips", "", {0, 0, 0}},
      {"Spine", "Hips", {0, 0.1, 0}},
      {"Chest", "Spine", {0, 0.2, 0}},
      {"Neck", "Chest", {0, 0.2, 0}},
      {"Head", "Neck", {0, 0.1, 0}, Vec3(0, 0.1, 0.05)},
  };
  for (double side : {1.0, -1.0}) {
    const std::string s = side > 0 ? "Left" : "Right", l = side > 0 ? "L" : "R";
    const std::string lower = side > 0 ? "l" : "r";
    b.push_back({s + "Shoulder", "Chest", {side * 0.05, 0.15, 0}});
    b.push_back({s + "Arm", s + "Shoulder", {side * 0.1, 0, 0}});
    b.push_back({s + "ForeArm", s + "Arm", {side * 0.25, 0, 0}});
    b.push_back({s + "Hand", s + "ForeArm", {side * 0.25, 0, 0}, Vec3(side * 0.1, 0, 0)});
    b.push_back({"Thumb", s + "Hand", {side * 0.02, 0, 0.03}});
    b.push_back({l + "HipJoint", "Hips", {side * 0.09, -0.05, 0}});
    b.push_back({"Knee_" + l, l + "HipJoint", {0, -0.45, 0}});
    b.push_back({s + "Foot", "Knee_" + l, {0, -0.45, 0}});
    b.push_back({lower + "_toe", s + "Foot", {0, -0.05, 0.12}});
  }
  return b;
}

JointMap map_of(const Clip& c) {
  Result<JointMap> m = map_joints(c.skeleton);
  REQUIRE_MESSAGE(m.ok(), (m ? "" : m.error().message));
  return *m;
}

// Every mirrored world position against its definition M P_σ(j), every frame.
double definition_error(const Clip& clip, const Clip& mirrored, const MirrorPlan& plan) {
  const Mat3 m = Mat3::Identity() - 2.0 * plan.normal * plan.normal.transpose();
  const std::vector<Vec3> p = world_positions(clip), q = world_positions(mirrored);
  const int joints = clip.joint_count();
  double worst = 0.0;
  for (int f = 0; f < clip.frame_count; ++f)
    for (int j = 0; j < joints; ++j) {
      const size_t base = static_cast<size_t>(f) * joints;
      worst = std::max(worst, (q[base + j] - m * p[base + plan.partner[j]]).norm());
    }
  return worst;
}

// Moves every joint of every frame, differently, and the root along a path.
void animate(Clip& c) {
  for (int f = 0; f < c.frame_count; ++f) {
    translation(c, f, c.skeleton.joints[0].name) =
        Vec3(0.3 * f - 0.2, 0.9 + 0.01 * f, 0.5 - 0.2 * f);
    for (int j = 0; j < c.joint_count(); ++j) {
      const Vec3 axis(std::sin(1.3 * j + f), std::cos(0.7 * j - f), std::sin(2.1 * f + j) + 0.2);
      c.rotations[static_cast<size_t>(f) * c.joint_count() + j] =
          about(axis, 10.0 + 7.0 * j + 5.0 * f);
    }
  }
}

}  // namespace

namespace {

// Why the T-posed dancer, changed by `change`, cannot be mirrored.
template <class Change>
std::string refusal(Change change) {
  std::vector<Bone> bones = t_pose();
  change(bones);
  const Clip c = clip_of(bones, 2);
  Result<Clip> r = mirror_clip(c, map_of(c));
  REQUIRE_FALSE(r.ok());
  return r.error().message;
}

}  // namespace

TEST_CASE("mirroring refuses what it cannot mirror, saying what") {
  // No sides at all.
  Clip chain = clip_of(
      {{"Hips", "", {0, 0, 0}}, {"Spine", "Hips", {0, 0.1, 0}}, {"Head", "Spine", {0, 0.1, 0}}}, 2);
  chain.path = "chain.bvh";
  Result<Clip> r = mirror_clip(chain, guess_joint_map(chain.skeleton));
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().message.rfind("chain.bvh: cannot mirror: no left/right sides found", 0) == 0);

  // Sides by name, but no hips or shoulders in the map to find the left-right axis.
  Clip legs = clip_of({{"Hips", "", {0, 0, 0}},
                       {"LeftLeg", "Hips", {0.1, -0.4, 0}},
                       {"RightLeg", "Hips", {-0.1, -0.4, 0}}},
                      2);
  r = mirror_clip(legs, guess_joint_map(legs.skeleton));
  REQUIRE_FALSE(r.ok());
  CHECK(test::contains(r.error().message, "no left and right hips or shoulders"));

  // A thumb on the left hand only: nothing on the right mirrors it.
  CHECK(test::contains(refusal([](std::vector<Bone>& bones) {
                         std::erase_if(bones, [](const Bone& b) {
                           return b.name == "Thumb" && b.parent == "RightHand";
                         });
                       }),
                       "asymmetric pairing: 'Thumb' has no partner under 'RightHand'"));
  // A right forearm that leaves the elbow 37 degrees off the left one's line, in the elbow's frame.
  CHECK(test::contains(refusal([](std::vector<Bone>& bones) {
                         for (Bone& b : bones)
                           if (b.name == "RightForeArm") b.offset = Vec3(-0.2, 0.15, 0);
                       }),
                       "the joint frames of 'LeftArm' and 'RightArm' are not mirror images"));
  // A left side joint whose partner sits under another parent.
  CHECK(test::contains(refusal([](std::vector<Bone>& bones) {
                         for (Bone& b : bones)
                           if (b.name == "RightShoulder") b.parent = "Spine";
                       }),
                       "'LeftShoulder' pairs with 'RightShoulder', but their parents 'Chest' and "
                       "'Spine' are not a left/right pair"));
}

TEST_CASE("side names swap in every spelling, keeping their case") {
  CHECK(side_swapped_name("LeftUpLeg") == "RightUpLeg");
  CHECK(side_swapped_name("mixamorig:RightHand") == "mixamorig:LeftHand");
  CHECK(side_swapped_name("LHipJoint") == "RHipJoint");
  CHECK(side_swapped_name("Hand_L") == "Hand_R");
  CHECK(side_swapped_name("hand.r") == "hand.l");
  CHECK(side_swapped_name("l_toe") == "r_toe");
  CHECK(side_swapped_name("LEFT_ARM") == "RIGHT_ARM");
  CHECK(side_swapped_name("Lft_Knee") == "Rgt_Knee");
  CHECK(side_swapped_name("RThumb1") == "LThumb1");
  for (const char* none : {"Hips", "LowerBack", "Rfoot", "Spine1", "Thumb", ""})
    CHECK(side_swapped_name(none).empty());
}

TEST_CASE("a hand-posed frame mirrors to the places worked out by hand") {
  Clip c = clip_of(t_pose(), 2);
  // Frame 0: the root at (0.5, 1, 0.2), the right arm raised (-90 about z turns -x into +y).
  translation(c, 0, "Hips") = Vec3(0.5, 1.0, 0.2);
  rotation(c, 0, "RightArm") = about(Vec3::UnitZ(), -90);
  // Frame 1: the same root turned 90 degrees about y, arms out: Ry(90) (x, y, z) = (z, y, -x).
  translation(c, 1, "Hips") = Vec3(0.5, 1.0, 0.2);
  rotation(c, 1, "Hips") = about(Vec3::UnitY(), 90);
  Result<MirrorPlan> plan = plan_mirror(c, map_of(c));
  REQUIRE_MESSAGE(plan.ok(), (plan ? "" : plan.error().message));
  CHECK(plan->normal.isApprox(Vec3::UnitX(), 1e-15));
  Result<Clip> m = mirror_clip(c, map_of(c));
  REQUIRE(m.ok());
  CHECK(m->name == "hand-made (mirror)");

  Pose before, after;
  forward_kinematics(c, 0, before);
  forward_kinematics(*m, 0, after);
  // By hand: the chest at (0.5, 1.3, 0.2), the shoulders 0.05 out and 0.15 up, the arms 0.1,
  // 0.25 and 0.25 further; the right one goes up from the right arm joint at (0.35, 1.45, 0.2).
  struct Place {
    const char* joint;
    Vec3 original, mirrored;
  };
  const Place frame0[] = {
      {"Hips", {0.5, 1.0, 0.2}, {-0.5, 1.0, 0.2}},
      {"RightHand", {0.35, 1.95, 0.2}, {-1.15, 1.45, 0.2}},
      {"LeftHand", {1.15, 1.45, 0.2}, {-0.35, 1.95, 0.2}},
      {"LeftForeArm", {0.9, 1.45, 0.2}, {-0.35, 1.7, 0.2}},
      {"RightFoot", {0.41, 0.05, 0.2}, {-0.59, 0.05, 0.2}},
  };
  for (const Place& p : frame0) {
    CAPTURE(p.joint);
    CHECK((before.positions[joint(c, p.joint)] - p.original).norm() < 1e-12);
    CHECK((after.positions[joint(c, p.joint)] - p.mirrored).norm() < 1e-12);
  }
  // Frame 1: the left hand's offset from the hips (0.65, 0.45, 0) turns to (0, 0.45, -0.65),
  // the right hand's (-0.65, 0.45, 0) to (0, 0.45, 0.65); the mirror turns the other way.
  forward_kinematics(c, 1, before);
  forward_kinematics(*m, 1, after);
  CHECK((before.positions[joint(c, "LeftHand")] - Vec3(0.5, 1.45, -0.45)).norm() < 1e-12);
  CHECK((after.positions[joint(c, "LeftHand")] - Vec3(-0.5, 1.45, 0.85)).norm() < 1e-12);
  CHECK((after.positions[joint(c, "RightHand")] - Vec3(-0.5, 1.45, -0.45)).norm() < 1e-12);
  CHECK(after.rotations[0].angularDistance(about(Vec3::UnitY(), -90)) < 1e-12);
  // A symmetric skeleton keeps its offsets; each joint keeps its name and channels.
  for (int j = 0; j < c.joint_count(); ++j) {
    CHECK((m->skeleton.joints[j].offset - c.skeleton.joints[j].offset).norm() < 1e-15);
    CHECK(m->skeleton.joints[j].name == c.skeleton.joints[j].name);
    CHECK(m->skeleton.joints[j].channels == c.skeleton.joints[j].channels);
  }
}

TEST_CASE("the root path is reflected and the mirror of the mirror is the clip") {
  Clip c = clip_of(t_pose(), 6);
  animate(c);
  const JointMap map = map_of(c);
  Result<MirrorPlan> plan = plan_mirror(c, map);
  REQUIRE_MESSAGE(plan.ok(), (plan ? "" : plan.error().message));
  const Clip once = apply_mirror(c, *plan);
  CHECK(definition_error(c, once, *plan) < 1e-12);
  for (int f = 0; f < c.frame_count; ++f) {
    const Vec3 t = c.translation(f, 0), u = once.translation(f, 0);
    CHECK((u - Vec3(-t.x(), t.y(), t.z())).norm() < 1e-15);
  }
  // Partners by the map, by each spelling of a side name, and the thumbs by their hands.
  for (auto [a, b] : {std::pair{"LeftArm", "RightArm"},
                      {"LeftShoulder", "RightShoulder"},
                      {"LHipJoint", "RHipJoint"},
                      {"Knee_L", "Knee_R"},
                      {"l_toe", "r_toe"}}) {
    CHECK(plan->partner[joint(c, a)] == joint(c, b));
  }
  const int left_thumb = c.skeleton.find("Thumb");
  CHECK(c.skeleton.joints[plan->partner[left_thumb]].parent == joint(c, "RightHand"));
  CHECK(plan->partner[joint(c, "Spine")] == joint(c, "Spine"));

  Result<Clip> twice = mirror_clip(*mirror_clip(c, map), map);
  REQUIRE(twice.ok());
  const std::vector<Vec3> p = world_positions(c), q = world_positions(*twice);
  double worst = 0.0, turn = 0.0;
  for (size_t i = 0; i < p.size(); ++i) {
    worst = std::max(worst, (p[i] - q[i]).norm());
    turn = std::max(turn, c.rotations[i].angularDistance(twice->rotations[i]));
  }
  CHECK(worst < 1e-9);
  CHECK(turn < 1e-9);
}

namespace {

// The same dancer in a rig like Bandai-Namco's: each bone along its joint's local x, the right
// side's frames the left's mirrored and turned half round (Maya's behaviour mirroring), and a
// rest pose that lies flat. Built from rest world frames W and positions P: o_c = W_pᵀ (P_c -
// P_p), and frame 0 is the upright rest pose (r_j = W_pᵀ W_j).
Clip behaviour_rig(int frames) {
  const Mat3 mirror_x = Vec3(-1, 1, 1).asDiagonal();
  const Mat3 up = about(Vec3::UnitZ(), 90).toRotationMatrix();     // local x up
  const Mat3 down = about(Vec3::UnitZ(), -90).toRotationMatrix();  // local x down
  struct Rest {
    Bone bone;
    Vec3 world;
    Mat3 frame;
  };
  std::vector<Rest> rest = {{{"joint_Root", "", {}}, {0, 0, 0}, Mat3::Identity()},
                            {{"Hips", "joint_Root", {}}, {0, 1, 0}, up},
                            {{"Spine", "Hips", {}}, {0, 1.1, 0}, up},
                            {{"Chest", "Spine", {}}, {0, 1.3, 0}, up},
                            {{"Neck", "Chest", {}}, {0, 1.5, 0}, up},
                            {{"Head", "Neck", {}}, {0, 1.6, 0}, up}};
  for (const char* side : {"L", "R"}) {
    const bool left = side[0] == 'L';
    const double x = left ? 1 : -1;
    // The left arm's frames are the world's; the right's are -M W_L (a proper rotation).
    const Mat3 arm = left ? Mat3::Identity() : Mat3(-mirror_x);
    const Mat3 leg = left ? down : Mat3(-mirror_x * down);
    const std::string s = std::string("_") + side;
    rest.push_back({{"Shoulder" + s, "Chest", {}}, {x * 0.05, 1.45, 0}, arm});
    rest.push_back({{"UpperArm" + s, "Shoulder" + s, {}}, {x * 0.15, 1.45, 0}, arm});
    rest.push_back({{"LowerArm" + s, "UpperArm" + s, {}}, {x * 0.4, 1.45, 0}, arm});
    rest.push_back({{"Hand" + s, "LowerArm" + s, {}}, {x * 0.65, 1.45, 0}, arm});
    rest.push_back({{"UpperLeg" + s, "Hips", {}}, {x * 0.09, 0.95, 0}, leg});
    rest.push_back({{"LowerLeg" + s, "UpperLeg" + s, {}}, {x * 0.09, 0.5, 0}, leg});
    rest.push_back({{"Foot" + s, "LowerLeg" + s, {}}, {x * 0.09, 0.05, 0}, leg});
  }
  std::vector<Bone> bones;
  for (const Rest& r : rest) {
    Bone b = r.bone;
    b.offset = Vec3::Zero();
    for (const Rest& p : rest)
      if (p.bone.name == b.parent) b.offset = p.frame.transpose() * (r.world - p.world);
    bones.push_back(b);
  }
  Clip c = clip_of(bones, frames);
  for (int f = 0; f < frames; ++f) {
    for (const Rest& r : rest) {
      Mat3 parent = Mat3::Identity();
      for (const Rest& p : rest)
        if (p.bone.name == r.bone.parent) parent = p.frame;
      rotation(c, f, r.bone.name) = Quat(parent.transpose() * r.frame);
    }
  }
  return c;
}

}  // namespace

TEST_CASE("a rig that mirrors its right side's frames keeps its skeleton and its symmetric pose") {
  Clip c = behaviour_rig(4);
  // Frames 1 to 3 move every joint a little, and turn the left upper arm about its bone by 100
  // degrees, which the right one never does: an asymmetric phrase, whose mean left arm is no
  // mirror of the mean right arm, must not turn the mirror's arm frames.
  for (int f = 1; f < 4; ++f) {
    for (int j = 0; j < c.joint_count(); ++j) {
      Quat& q = c.rotations[static_cast<size_t>(f) * c.joint_count() + j];
      q = q * about(Vec3(std::sin(j + f), std::cos(2.0 * j), 1.0), 4.0 * f + j);
    }
    rotation(c, f, "UpperArm_L") = rotation(c, f, "UpperArm_L") * about(Vec3::UnitX(), 100);
  }
  const JointMap map = map_of(c);
  Result<MirrorPlan> plan = plan_mirror(c, map);
  REQUIRE_MESSAGE(plan.ok(), (plan ? "" : plan.error().message));
  // The rest pose lies flat (the hips one above the other), so frame 0 gives the axis.
  CHECK(plan->normal.isApprox(Vec3::UnitX(), 1e-15));
  const Clip m = apply_mirror(c, *plan);
  CHECK(definition_error(c, m, *plan) < 1e-12);
  for (int j = 0; j < c.joint_count(); ++j) {
    CAPTURE(c.skeleton.joints[j].name);
    CHECK((m.skeleton.joints[j].offset - c.skeleton.joints[j].offset).norm() < 1e-12);
    // The upright rest pose is its own mirror, in every local rotation (no joint turned about
    // its bone, which the positions alone would not show).
    CHECK(m.rotation(0, j).angularDistance(c.rotation(0, j)) < 1e-12);
  }
  // The limbs' frames map by -I, the hips' by their own left-right axis (local y).
  for (const char* limb : {"Shoulder_L", "UpperArm_L", "LowerArm_L", "Hand_L", "Foot_R"})
    CHECK(plan->frame[joint(c, limb)].isApprox(-Mat3::Identity(), 1e-15));
  CHECK(plan->frame[joint(c, "Hips")].isApprox(Mat3(Vec3(1, -1, 1).asDiagonal()), 1e-15));
  const Clip back = apply_mirror(m, *plan_mirror(m, map));
  for (size_t i = 0; i < c.rotations.size(); ++i)
    CHECK(back.rotations[i].angularDistance(c.rotations[i]) < 1e-9);
}

TEST_CASE("CMU and Bandai-Namco files mirror to their definition and back") {
  KS_REQUIRE_CMU();
  std::vector<std::string> files = {test::cmu_bvh("01_01.bvh")};
  const std::string bandai = test::shared_mocap("bandai1/data/dataset-1_walk_normal_001.bvh");
  if (test::exists(bandai)) files.push_back(bandai);
  for (const std::string& file : files) {
    CAPTURE(file);
    Result<LoadedClip> loaded = load_clip(file);
    REQUIRE(loaded.ok());
    Result<LoadedClip> mirrored = mirror_loaded_clip(*loaded);
    REQUIRE_MESSAGE(mirrored.ok(), (mirrored ? "" : mirrored.error().message));
    CHECK(mirrored->clip.path == file);
    Result<MirrorPlan> plan = plan_mirror(loaded->clip, loaded->map);
    REQUIRE(plan.ok());
    CHECK(definition_error(loaded->clip, mirrored->clip, *plan) < 1e-9);
    // Real rigs are nearly symmetric: each offset moves by under 15 % of its bone (CMU's left
    // fingers are 13 % longer than its right ones).
    for (int j = 0; j < loaded->clip.joint_count(); ++j) {
      const Vec3 a = loaded->clip.skeleton.joints[j].offset,
                 b = mirrored->clip.skeleton.joints[j].offset;
      CHECK((a - b).norm() <= 0.15 * a.norm() + 1e-9);
    }
    Result<LoadedClip> back = mirror_loaded_clip(*mirrored);
    REQUIRE(back.ok());
    const std::vector<Vec3> p = world_positions(loaded->clip), q = world_positions(back->clip);
    double worst = 0.0;
    for (size_t i = 0; i < p.size(); ++i) worst = std::max(worst, (p[i] - q[i]).norm());
    CHECK(worst < 1e-9);
  }
}
