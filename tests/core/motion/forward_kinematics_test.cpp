// Forward kinematics on hand-made skeletons with answers worked out by hand.

#include <doctest/doctest.h>

#include "core/motion/bvh.h"
#include "core/motion/forward_kinematics.h"

using namespace ks;

namespace {

// A root with 6 channels and one child with three rotation channels in `order`, whose own child
// (an End Site stand-in joint) sits at offset (1, 2, 3).
std::string chain(const std::string& order, const std::string& frame) {
  std::string rot;
  for (char axis : order) rot += std::string(" ") + axis + "rotation";
  return "HIERARCHY\nROOT Root\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition "
         "Zrotation Xrotation Yrotation\n"
         " JOINT A\n {\n  OFFSET 0 0 0\n  CHANNELS 3" +
         rot +
         "\n"
         "  JOINT B\n  {\n   OFFSET 1 2 3\n   CHANNELS 0\n  }\n }\n}\nMOTION\nFrames: 1\nFrame "
         "Time: 0.1\n" +
         frame + "\n";
}

Vec3 joint_b(const std::string& order, const std::string& frame) {
  Result<BvhData> d = parse_bvh(chain(order, frame), "chain.bvh");
  REQUIRE(d.ok());
  Clip clip = clip_from_bvh(*d, "chain.bvh");
  Pose pose;
  forward_kinematics(clip, 0, pose);
  return pose.positions[2];
}

}  // namespace

TEST_CASE("each rotation order composes intrinsically in the listed order") {
  // With 90 degrees on all three channels: Rx90 (x,y,z)->(x,-z,y), Ry90 (x,y,z)->(z,y,-x),
  // Rz90 (x,y,z)->(-y,x,z), applied right to left to (1,2,3).
  struct Case {
    const char* order;
    Vec3 expected;
  };
  const Case cases[] = {
      {"XYZ", {3, -2, 1}}, {"XZY", {-2, 1, 3}}, {"YXZ", {1, -3, 2}},
      {"YZX", {2, 1, -3}}, {"ZXY", {-1, 3, 2}}, {"ZYX", {3, 2, -1}},
  };
  for (const Case& c : cases) {
    CAPTURE(c.order);
    const Vec3 p = joint_b(c.order, "0 0 0 0 0 0 90 90 90");
    CHECK((p - c.expected).norm() < 1e-9);
  }
}

TEST_CASE("root translation and rotation carry the children, positions replace offsets") {
  // Root at (10, 0, -2) rotated 90 about z (its ZXY channels: Z=90): B = (10,0,-2) + Rz90 (1,2,3).
  const Vec3 p = joint_b("XYZ", "10 0 -2 90 0 0 0 0 0");
  CHECK((p - Vec3(10 - 2, 1, -2 + 3)).norm() < 1e-9);

  // A 6-channel child: its position channels replace its OFFSET (here 5 5 5 -> 0 1 0).
  const char* text =
      "HIERARCHY\nROOT R\n{\n OFFSET 7 7 7\n CHANNELS 3 Xposition Yposition Zposition\n"
      " JOINT C\n {\n  OFFSET 5 5 5\n  CHANNELS 6 Xposition Yposition Zposition Yrotation "
      "Xrotation Zrotation\n"
      "  End Site\n  {\n   OFFSET 0 0 1\n  }\n }\n}\nMOTION\nFrames: 1\nFrame Time: 0.5\n1 2 3 0 1 "
      "0 90 0 0\n";
  Result<BvhData> d = parse_bvh(text, "six.bvh");
  REQUIRE(d.ok());
  Clip clip = clip_from_bvh(*d, "six.bvh");
  Pose pose;
  forward_kinematics(clip, 0, pose);
  CHECK((pose.positions[0] - Vec3(1, 2, 3)).norm() < 1e-12);  // root OFFSET replaced too
  CHECK((pose.positions[1] - Vec3(1, 3, 3)).norm() < 1e-12);
  // C's rotation is Ry(90): its local +z maps to world +x.
  CHECK((pose.rotations[1] * Vec3::UnitZ() - Vec3::UnitX()).norm() < 1e-12);
}

TEST_CASE("arbitrary angles match an independent axis-angle composition") {
  const Vec3 p = joint_b("YZX", "0 0 0 0 0 0 30 -45 120");
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(30 * EIGEN_PI / 180, Vec3::UnitY()) *
                             Eigen::AngleAxisd(-45 * EIGEN_PI / 180, Vec3::UnitZ()) *
                             Eigen::AngleAxisd(120 * EIGEN_PI / 180, Vec3::UnitX()))
                                .toRotationMatrix();
  CHECK((p - r * Vec3(1, 2, 3)).norm() < 1e-12);
}
